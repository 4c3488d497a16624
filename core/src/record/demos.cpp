// libhebbsim_demos: see record/demos.hpp.
#include "record/demos.hpp"

#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <hebbsim/files.hpp>
#include <hebbsim/signals.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "record/hdf5.hpp"
#include "record/world_state.hpp"

namespace hebbsim {

namespace {

constexpr const char* kDemosFormat = "hebbsim.demos/2";
constexpr int kGymEnvType = 2;  // robomimic's EnvType.GYM_TYPE

void write_attr(hid_t on, const char* name, const std::string& value) {
  Handle type(string_type(), H5Tclose, "make a string type");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar");
  Handle attr(H5Acreate2(on, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("write attribute ") + name);
  const char* text = value.c_str();
  check(H5Awrite(attr, type, &text), "write " + std::string(name));
}

void write_attr(hid_t on, const char* name, double value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar");
  Handle attr(H5Acreate2(on, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("write attribute ") + name);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "write " + std::string(name));
}

void write_attr(hid_t on, const char* name, long long value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar");
  Handle attr(H5Acreate2(on, name, H5T_NATIVE_LLONG, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("write attribute ") + name);
  check(H5Awrite(attr, H5T_NATIVE_LLONG, &value), "write " + std::string(name));
}

// Creation properties of a group or dataset without modification times: the same run gives
// the same bytes.
hid_t untimed(hid_t property_class) {
  const hid_t plist = H5Pcreate(property_class);
  if (plist >= 0) H5Pset_obj_track_times(plist, false);
  return plist;
}

hid_t create_group(hid_t parent, const std::string& name) {
  Handle plist(untimed(H5P_GROUP_CREATE), H5Pclose, "make group properties");
  return H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, plist, H5P_DEFAULT);
}

// rows x cols of `type` (a native type matching T); `rows` alone for cols 0, unless `matrix`
// (a signal of no channels is rows x 0, for readers to tell it from one of one channel).
template <class T>
void write_dataset(hid_t group, const std::string& name, hid_t type, const std::vector<T>& data,
                   hsize_t rows, hsize_t cols, bool matrix = false) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(matrix || cols ? 2 : 1, dims, nullptr), H5Sclose,
               "make a data space");
  Handle plist(untimed(H5P_DATASET_CREATE), H5Pclose, "make dataset properties");
  Handle set(H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, plist, H5P_DEFAULT),
             H5Dclose, "create dataset " + name);
  if (!data.empty())
    check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write " + name);
}

// A robomimic filter key: the names of some demonstrations, as NumPy's dtype 'S' (fixed
// length, null-padded), replaced when it exists.
void write_filter_key(hid_t mask, const std::string& key, const std::vector<std::string>& demos) {
  if (H5Lexists(mask, key.c_str(), H5P_DEFAULT) > 0) H5Ldelete(mask, key.c_str(), H5P_DEFAULT);
  size_t width = 1;
  for (const std::string& d : demos) width = std::max(width, d.size());
  std::vector<char> text(width * demos.size(), '\0');
  for (size_t i = 0; i < demos.size(); ++i)
    std::copy(demos[i].begin(), demos[i].end(), &text[i * width]);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "make a string type");
  check(H5Tset_size(type, width), "size a string type");
  check(H5Tset_strpad(type, H5T_STR_NULLPAD), "pad a string type");
  write_dataset(mask, key, type, text, demos.size(), 0);
}

class Hdf5Recorder : public DemoRecorder {
 public:
  Hdf5Recorder(const std::string& path, const ExperimentSpec& spec, const Fingerprint& fingerprint,
               bool learning_only);
  ~Hdf5Recorder() override;
  void on_network_inputs(const TickView& view) override;
  void on_control_tick(const TickView& view) override;
  void on_attempt_end(const AttemptResult& result, SimWorld* world) override;
  int demos() const override { return demos_; }
  void finish() override;

 private:
  void write_demo(const AttemptResult& result);
  void write_signals(hid_t demo, const char* group, hsize_t from);
  struct File;
  std::unique_ptr<File> file_;
  bool learning_only_;
  std::vector<double> times_;
  std::vector<std::string> names_;  // the signals, fixed at the first sample
  std::map<std::string, std::vector<Channel>> channels_;
  std::map<std::string, std::vector<double>> rows_;  // signal -> samples x channels, flat
  std::vector<Channel> action_channels_;
  std::vector<double> actions_, states_;  // executed: samples x joints; samples x state
  std::vector<std::string> state_names_;
  std::vector<unsigned char> teacher_acts_;  // per sample
  int demos_ = 0;
  long long samples_ = 0;
  std::vector<std::string> learning_demos_, learned_demos_;
};

// Created at the first demonstration (a run refused at setup writes nothing), at its staging
// name (files.hpp), put in place by finish(): a killed or failed run leaves DEMOS.partial.h5
// with the demonstrations it finished, and DEMOS.h5 as it was.
struct Hdf5Recorder::File {
  hid_t file = -1, data = -1, mask = -1;
  std::unique_ptr<StagedOutput> out;
  std::string env_args;
  Fingerprint fingerprint;

  void open() {
    if (file >= 0) return;
    // At exit, libhdf5 would close a file a full disk left half-written, and crash doing it:
    // a dataset that failed is left at its staging name instead.
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are ours to report
    const std::filesystem::path dir = std::filesystem::path(out->staging()).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);  // "d.h5": the current one
    Handle plist(untimed(H5P_FILE_CREATE), H5Pclose, "make file properties");  // the root's
    file = H5Fcreate(out->staging().c_str(), H5F_ACC_TRUNC, plist, H5P_DEFAULT);
    if (file < 0) throw FileError(out->path(), "cannot create " + out->staging());
    data = create_group(file, "data");
    mask = create_group(file, "mask");
    if (data < 0 || mask < 0) throw FileError(out->staging(), "cannot write the dataset");
    write_attr(data, "format", std::string(kDemosFormat));
    write_attr(data, "env_args", env_args);
    write_attr(data, "hebbsim_fingerprint", fingerprint.hash);
    write_attr(data, "hebbsim_fingerprint_parts", fingerprint.parts_json());
  }
  // False when the file could not be written whole (a full disk).
  bool close() {
    const bool ok = (mask < 0 || H5Gclose(mask) >= 0) && (data < 0 || H5Gclose(data) >= 0) &&
                    (file < 0 || H5Fclose(file) >= 0);
    mask = data = file = -1;
    return ok;
  }
};

// robomimic's env_args: EnvUtils rebuilds the environment as type `type` (2: a Gym-API one)
// from `env_kwargs`, here those of hebbsim.Env: the resolved experiment and the seed.
Hdf5Recorder::Hdf5Recorder(const std::string& path, const ExperimentSpec& spec,
                           const Fingerprint& fingerprint, bool learning_only)
    : file_(std::make_unique<File>()), learning_only_(learning_only) {
  file_->out = std::make_unique<StagedOutput>(path);
  file_->fingerprint = fingerprint;
  file_->env_args =
      nlohmann::ordered_json{
          {"env_name", spec.name},
          {"type", kGymEnvType},
          {"env_kwargs", {{"config", spec.config.to_yaml()}, {"seed", spec.seed}}}}
          .dump();
}

Hdf5Recorder::~Hdf5Recorder() { file_->close(); }

void Hdf5Recorder::finish() {
  file_->open();  // a run without demonstrations still gives a dataset, with none
  if (!file_->close()) throw FileError(file_->out->staging(), "cannot write (closing it failed)");
  file_->out->commit();
}

void Hdf5Recorder::on_network_inputs(const TickView& view) {
  if (learning_only_ && !view.attempt.learn) return;
  if (times_.empty()) {  // the attempt's first sample fixes the signals and their layouts
    names_ = view.bus.names();
    channels_.clear();
    rows_.clear();
    for (const std::string& n : names_) channels_[n] = view.bus.get(n).channels;
  }
  times_.push_back(view.attempt.time_s);
  // Who acts as the networks see it (they learn while the teacher does).
  const Signal* actor = view.bus.find(signals::kActor);
  teacher_acts_.push_back(!actor || actor->values.empty() || actor->values[0] < 0.5);
  for (const std::string& n : names_) {
    const Signal* s = view.bus.find(n);
    std::vector<double>& r = rows_[n];
    if (s && s->values.size() == channels_[n].size())
      r.insert(r.end(), s->values.begin(), s->values.end());
    else
      r.insert(r.end(), channels_[n].size(), std::nan(""));
  }
}

// After arbitration: what the arm executes until the next control tick, who acts, and the
// state the world is in (stepped up to this tick).
void Hdf5Recorder::on_control_tick(const TickView& view) {
  if (learning_only_ && !view.attempt.learn) return;
  const Signal& arm = view.bus.get(signals::kArmCommand);
  if (actions_.empty()) action_channels_ = arm.channels;
  if (arm.values.size() == action_channels_.size())
    actions_.insert(actions_.end(), arm.values.begin(), arm.values.end());
  else
    actions_.insert(actions_.end(), action_channels_.size(), std::nan(""));
  if (view.world) {
    if (state_names_.empty()) state_names_ = state_names(*view.world);
    const std::vector<double> s = run_state(view.attempt, *view.world);
    states_.insert(states_.end(), s.begin(), s.end());
  }
}

// The signals as `group` (obs, or next_obs: the samples from `from` on, the last repeated:
// an attempt ends before another control tick).
void Hdf5Recorder::write_signals(hid_t demo, const char* group, hsize_t from) {
  const hsize_t t = times_.size();
  Handle obs(create_group(demo, group), H5Gclose, std::string("create ") + group);
  for (const std::string& n : names_) {
    const hsize_t cols = channels_[n].size();
    std::vector<double> rows(rows_[n].begin() + from * cols, rows_[n].end());
    if (from && t) rows.insert(rows.end(), rows_[n].end() - cols, rows_[n].end());
    write_dataset(obs, n, H5T_NATIVE_DOUBLE, rows, t, cols, true);
    nlohmann::json channels = nlohmann::json::array();
    for (const Channel& c : channels_[n])
      channels.push_back({{"name", c.name},
                          {"min", c.min},
                          {"max", c.max},
                          {"neurons", c.neurons},
                          {"unit", c.unit}});
    Handle set(H5Dopen2(obs, n.c_str(), H5P_DEFAULT), H5Dclose, "open " + n);
    write_attr(set, "channels", channels.dump());
  }
}

void Hdf5Recorder::on_attempt_end(const AttemptResult& result, SimWorld*) {
  if (learning_only_ && !result.attempt.learn) return;
  try {
    write_demo(result);
  } catch (const FileError&) {
    throw;
  } catch (const std::runtime_error& e) {  // libhdf5 refused (a full disk): name the file
    throw FileError(file_->out->staging(), std::string("cannot write: ") + e.what());
  }
}

void Hdf5Recorder::write_demo(const AttemptResult& result) {
  file_->open();
  const AttemptInfo& a = result.attempt;
  const std::string name = "demo_" + std::to_string(demos_);
  Handle demo(create_group(file_->data, name), H5Gclose, "create " + name);
  const hsize_t t = times_.size();
  write_attr(demo, "num_samples", static_cast<long long>(t));
  write_attr(demo, "number", static_cast<long long>(a.number));
  write_attr(demo, "index", static_cast<long long>(a.index));
  write_attr(demo, "phase", a.phase);
  write_attr(demo, "learn", static_cast<long long>(a.learn));
  write_attr(demo, "hypothesis", static_cast<long long>(a.hypothesis));
  write_attr(demo, "takeover_s", a.takeover_s);
  write_attr(demo, "time_limit_s", a.time_limit_s);
  write_attr(demo, "tasks", nlohmann::json(a.tasks).dump());
  write_attr(demo, "success", static_cast<long long>(result.success));
  write_attr(demo, "reason", result.reason);
  write_attr(demo, "robot_from_s", result.robot_from_s);
  write_attr(demo, "stopped_at_s", result.stopped_at_s);
  write_dataset(demo, "time", H5T_NATIVE_DOUBLE, times_, t, 0);
  write_signals(demo, "obs", 0);
  write_signals(demo, "next_obs", 1);
  // The executed command (the arbiter's arm.command) and the teacher's, deg/s.
  const hsize_t joints = action_channels_.size();
  write_dataset(demo, "actions", H5T_NATIVE_DOUBLE, actions_, t, joints);
  if (rows_.count(signals::kTeacherCommand))
    write_dataset(demo, "actions_teacher", H5T_NATIVE_DOUBLE, rows_[signals::kTeacherCommand], t,
                  channels_[signals::kTeacherCommand].size());
  for (const char* set : {"actions", "actions_teacher"})
    if (H5Lexists(demo, set, H5P_DEFAULT) > 0) {
      Handle d(H5Dopen2(demo, set, H5P_DEFAULT), H5Dclose, std::string("open ") + set);
      nlohmann::json joints_json = nlohmann::json::array();
      for (const Channel& c : action_channels_) joints_json.push_back(c.name);
      write_attr(d, "unit", std::string("deg/s"));
      write_attr(d, "joints", joints_json.dump());
    }
  // The samples a network learned from: a learning phase's successful attempt, the teacher
  // acting (a network commits only what it learned in a successful attempt).
  std::vector<unsigned char> learned(t, 0);
  for (hsize_t i = 0; i < t; ++i) learned[i] = a.learn && result.success && teacher_acts_[i];
  write_dataset(demo, "learned", H5T_NATIVE_UCHAR, learned, t, 0);
  write_dataset(demo, "states", H5T_NATIVE_DOUBLE, states_, t, state_names_.size());
  {
    Handle d(H5Dopen2(demo, "states", H5P_DEFAULT), H5Dclose, "open states");
    write_attr(d, "names", nlohmann::json(state_names_).dump());
  }
  std::vector<double> rewards(t, 0.0);
  std::vector<unsigned char> dones(t, 0);
  if (t) {
    dones.back() = 1;
    rewards.back() = result.success ? 1.0 : 0.0;
  }
  write_dataset(demo, "rewards", H5T_NATIVE_DOUBLE, rewards, t, 0);
  write_dataset(demo, "dones", H5T_NATIVE_UCHAR, dones, t, 0);
  if (a.learn) learning_demos_.push_back(name);
  if (std::count(learned.begin(), learned.end(), 1)) learned_demos_.push_back(name);
  samples_ += static_cast<long long>(t);
  ++demos_;
  // The file is whole after every demonstration: a killed run keeps the ones it finished.
  for (const char* attr : {"total", "num_demos"})
    if (H5Aexists(file_->data, attr) > 0) H5Adelete(file_->data, attr);
  write_attr(file_->data, "total", samples_);
  write_attr(file_->data, "num_demos", static_cast<long long>(demos_));
  // robomimic's split of the demonstrations (every tenth held out), and what networks learn.
  std::vector<std::string> train, valid;
  for (size_t i = 0; i < learning_demos_.size(); ++i)
    (i % 10 == 9 ? valid : train).push_back(learning_demos_[i]);
  write_filter_key(file_->mask, "train", train);
  write_filter_key(file_->mask, "valid", valid);
  write_filter_key(file_->mask, "learned", learned_demos_);
  check(H5Fflush(file_->file, H5F_SCOPE_GLOBAL), "flush " + file_->out->staging());
  times_.clear();
  actions_.clear();
  states_.clear();
  teacher_acts_.clear();
}

}  // namespace
}  // namespace hebbsim

extern "C" __attribute__((visibility("default"))) hebbsim::DemoRecorder* hebbsim_record_demos(
    const std::string& path, const hebbsim::ExperimentSpec& spec,
    const hebbsim::Fingerprint& fingerprint, bool learning_only) {
  return new hebbsim::Hdf5Recorder(path, spec, fingerprint, learning_only);
}
