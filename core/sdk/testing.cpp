#include <hebbsim/testing.hpp>
#include <iostream>
#include <stdexcept>

namespace hebbsim::testing {

FakeWorld::FakeWorld() {
  joints_ = {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow",
             "wrist_prosup",   "wrist_pitch",   "wrist_yaw",    "neck_pitch",
             "neck_roll",      "neck_yaw",      "eyes_tilt",    "eyes_pan"};
  angles_.assign(joints_.size(), 0.0);
  commanded_.assign(joints_.size(), 0.0);
  limits_.assign(joints_.size(), {-3.2, 3.2});
  jacobian_ = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(joints_.size()));
  CameraSpec eye;
  eye.name = "left_eye";
  add_camera(eye, Eigen::Isometry3d::Identity());
}

int FakeWorld::joint_index(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i] == name) return static_cast<int>(i);
  throw std::invalid_argument("unknown joint '" + name + "'");
}

void FakeWorld::set_joint_angle(const std::string& joint, double rad) {
  angles_[joint_index(joint)] = rad;
}

void FakeWorld::set_joint_limits(const std::string& joint, double lower, double upper) {
  limits_[joint_index(joint)] = {lower, upper};
}

void FakeWorld::add_camera(const CameraSpec& spec, const Eigen::Isometry3d& pose) {
  cameras_.push_back(spec);
  camera_poses_[spec.name] = pose;
  Image black;
  black.width = spec.width;
  black.height = spec.height;
  black.rgb.assign(3 * static_cast<size_t>(spec.width) * spec.height, 0);
  images_[spec.name] = std::move(black);
}

void FakeWorld::set_image(const std::string& camera, Image image) {
  if (!images_.count(camera)) throw std::invalid_argument("no camera '" + camera + "'");
  images_[camera] = std::move(image);
}

int FakeWorld::add_object(const ObjectSpec& spec) {
  objects_.push_back(spec);
  poses_.push_back(spec.pose);
  return static_cast<int>(objects_.size()) - 1;
}

Eigen::MatrixXd FakeWorld::hand_jacobian(const std::vector<int>& joints) const {
  Eigen::MatrixXd j(6, static_cast<Eigen::Index>(joints.size()));
  for (size_t i = 0; i < joints.size(); ++i)
    j.col(static_cast<Eigen::Index>(i)) = jacobian_.col(joints[i]);
  return j;
}

Eigen::Isometry3d FakeWorld::camera_pose(const std::string& camera) const {
  auto it = camera_poses_.find(camera);
  if (it == camera_poses_.end()) throw std::invalid_argument("no camera '" + camera + "'");
  return it->second;
}

std::vector<std::string> FakeWorld::object_names() const {
  std::vector<std::string> names;
  for (const ObjectSpec& o : objects_) names.push_back(o.name);
  return names;
}

std::vector<Visual> FakeWorld::visuals() const {
  std::vector<Visual> out;
  for (size_t i = 0; i < objects_.size(); ++i)
    out.push_back({objects_[i].shape, objects_[i].size, objects_[i].rgba, poses_[i]});
  return out;
}

const Image& FakeWorld::render(const std::string& camera) const {
  auto it = images_.find(camera);
  if (it == images_.end()) throw std::invalid_argument("no camera '" + camera + "'");
  return it->second;
}

// ---- TestContext ----

struct TestContext::Shared {
  World* world = nullptr;
  std::string output_dir;
  Bus bus;
  AttemptInfo attempt;
  bool ended = false, success = false;
  std::string reason;
  std::vector<std::pair<std::string, std::string>> annotations;
  std::vector<TestContext*> members;  // every context on these signals, for commit()
};

TestContext::TestContext(World* world, std::string instance, std::uint64_t seed, double rate_hz,
                         std::string output_dir)
    : shared_(std::make_shared<Shared>()),
      instance_(std::move(instance)),
      rate_hz_(rate_hz),
      rng_(seed),
      ports_{"plugin instance '" + instance_ + "'", {}, {}},
      bus_(shared_->bus.client(&ports_)) {
  shared_->world = world;
  shared_->output_dir = std::move(output_dir);
  shared_->members.push_back(this);
}

TestContext::TestContext(TestContext& share_with, std::string instance, std::uint64_t seed,
                         double rate_hz)
    : shared_(share_with.shared_),
      instance_(std::move(instance)),
      rate_hz_(rate_hz),
      rng_(seed),
      ports_{"plugin instance '" + instance_ + "'", {}, {}},
      bus_(shared_->bus.client(&ports_)) {
  shared_->members.push_back(this);
}

TestContext::~TestContext() {
  auto& m = shared_->members;
  m.erase(std::remove(m.begin(), m.end(), this), m.end());
}

AttemptInfo& TestContext::attempt_info() { return shared_->attempt; }
const AttemptInfo& TestContext::attempt() const { return shared_->attempt; }
Bus& TestContext::signals() { return shared_->bus; }
const std::string& TestContext::output_dir() const { return shared_->output_dir; }

void TestContext::commit() {
  shared_->bus.commit();
  bool copied = false;
  for (TestContext* member : shared_->members)
    for (const auto& [own, shared] : member->shares_)
      if (const Signal* s = shared_->bus.find(own)) {
        shared_->bus.publish(shared, *s);
        copied = true;
      }
  if (copied) shared_->bus.commit();
}

void TestContext::next_attempt() {
  Shared& s = *shared_;
  s.ended = s.success = false;
  s.reason.clear();
  s.annotations.clear();
  s.attempt.time_s = 0;
  ++s.attempt.number;
  ++s.attempt.index;
}

bool TestContext::ended() const { return shared_->ended; }
bool TestContext::success() const { return shared_->success; }
const std::string& TestContext::reason() const { return shared_->reason; }
const std::vector<std::pair<std::string, std::string>>& TestContext::annotations() const {
  return shared_->annotations;
}
std::string TestContext::annotation(const std::string& column) const {
  for (const auto& [c, v] : shared_->annotations)
    if (c == column) return v;
  return "";
}

void TestContext::log(const std::string& message) {
  log_.push_back(message);
  if (verbose) std::cerr << instance_ << ": " << message << "\n";
}

void TestContext::publishes(const std::string& signal, const Location&,
                            const std::vector<Channel>&) {
  ports_.publishes.insert(signal);
}
void TestContext::reads(const std::string& signal, const Location&, Need) {
  ports_.reads.insert(signal);
}
void TestContext::shares(const std::string& signal, const std::string& shared) {
  if (!ports_.publishes.count(signal))
    throw std::logic_error(ports_.client + " shares '" + signal + "', which it does not publish");
  shares_.emplace_back(signal, shared);
}

bool TestContext::has_world() const { return shared_->world != nullptr; }
const World& TestContext::world() const {
  if (!shared_->world) throw std::logic_error("this TestContext has no world");
  return *shared_->world;
}
World& TestContext::edit_world() {
  if (!shared_->world) throw std::logic_error("this TestContext has no world");
  return *shared_->world;
}

void TestContext::end_attempt(bool success, const std::string& reason) {
  if (shared_->ended) return;  // the first verdict stands
  shared_->ended = true;
  shared_->success = success;
  shared_->reason = reason;
}

void TestContext::annotate(const std::string& column, const std::string& value) {
  for (auto& [c, v] : shared_->annotations)
    if (c == column) {
      v = value;
      return;
    }
  shared_->annotations.emplace_back(column, value);
}

void TestContext::save_image(const std::string& file, const Image& image, const Overlay& overlay,
                             int scale) {
  saved_.push_back({file, image, overlay, scale});
}

}  // namespace hebbsim::testing
