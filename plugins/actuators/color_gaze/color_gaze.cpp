// Actuator: a gaze that tracks a colour, as the paper's iCub tracks the red cup (§V). Each
// tick it segments the eye image in HSV (OpenCV's 8-bit ranges: hue 0-179, saturation and
// value 0-255; a hue range with hue_min > hue_max wraps around 180, as red does), takes the
// largest connected blob, and turns the neck and eyes so that its centroid moves to the
// image centre (the hand-following gaze's proportional law, on the blob's direction
// instead of the palm's). No blob: the head holds still. Publishes <instance>.blob.
#include <array>
#include <cmath>
#include <cstdint>
#include <hebbsim/plugin.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "head_turn.hpp"

namespace {

using hebbsim::ParamSpec;
using hebbsim::ParamType;
constexpr double kDeg = M_PI / 180.0;

class ColorGaze : public hebbsim::Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        {"camera", ParamType::String, "left_eye", "the camera whose image is segmented and turned"},
        {"joints", ParamType::Strings, "[neck_pitch, neck_yaw, eyes_tilt, eyes_pan]",
         "head joints the controller turns (it shares the rotation among them, least norm)"},
        ParamSpec{"hue_min", ParamType::Int, "170",
                  "lowest hue of the colour (OpenCV 0-179); above hue_max the range wraps "
                  "around 180 (red: 170 to 10)"}
            .in(0, 179),
        ParamSpec{"hue_max", ParamType::Int, "10", "highest hue of the colour"}.in(0, 179),
        ParamSpec{"sat_min", ParamType::Int, "120", "lowest saturation (0-255)"}.in(0, 255),
        ParamSpec{"sat_max", ParamType::Int, "255", "highest saturation"}.in(0, 255),
        ParamSpec{"val_min", ParamType::Int, "50", "lowest value (0-255)"}.in(0, 255),
        ParamSpec{"val_max", ParamType::Int, "255", "highest value"}.in(0, 255),
        ParamSpec{"min_area", ParamType::Int, "10",
                  "px: a smaller largest blob counts as nothing seen (noise, a sliver at the "
                  "image edge)"}
            .in(1, 1e7),
        ParamSpec{"gain", ParamType::Double, "3", "1/s: angular rate per radian of gaze error"}
            .above(0),
        ParamSpec{"max_speed", ParamType::Double, "30", "deg/s, the fastest any gaze joint turns"}
            .above(0),
        ParamSpec{"dead_zone", ParamType::Double, "0.5",
                  "deg: gaze errors below this are left alone"}
            .at_least(0),
    };
  }

  void configure(const hebbsim::Params& params, hebbsim::Context& ctx) override {
    camera_ = hebbsim::gaze::find_camera(ctx.world(), params, "camera");
    joints_ = hebbsim::gaze::head_joints(ctx.world(), params, "joints");
    auto range = [&](const char* low, const char* high, bool wraps) {
      const int lo = static_cast<int>(params.get_int(low)),
                hi = static_cast<int>(params.get_int(high));
      if (lo > hi && !wraps)
        params.fail(low, std::string(low) + " " + std::to_string(lo) + " is above " + high + " " +
                             std::to_string(hi) + " (only the hue wraps around)");
      return std::make_pair(lo, hi);
    };
    std::tie(hue_min_, hue_max_) = range("hue_min", "hue_max", true);
    const auto [s_lo, s_hi] = range("sat_min", "sat_max", false);
    const auto [v_lo, v_hi] = range("val_min", "val_max", false);
    low_ = {s_lo, v_lo};
    high_ = {s_hi, v_hi};
    min_area_ = static_cast<int>(params.get_int("min_area"));
    gain_ = params.get_double("gain");
    max_speed_ = params.get_double("max_speed") * kDeg;
    dead_zone_ = params.get_double("dead_zone") * kDeg;
    signal_ = ctx.instance() + ".blob";
    ctx.publishes(signal_, {}, channels());
  }

  void start(hebbsim::Context& ctx) override { ctx.bus().publish(signal_, {channels(), blob()}); }

  void begin_attempt(hebbsim::Context& ctx) override {
    seen_ = false;
    ctx.bus().set(signal_, blob());
  }

  void step(hebbsim::Context& ctx) override {
    const hebbsim::World& world = ctx.world();
    find_blob(world.render(camera_.name));
    ctx.bus().set(signal_, blob());
    Eigen::VectorXd rates = Eigen::VectorXd::Zero(static_cast<long>(joints_.size()));
    if (seen_) {
      const Eigen::Isometry3d eye = world.camera_pose(camera_.name);
      // The blob's direction through the pinhole (pixel centres at integer coordinates).
      const Eigen::Vector3d ray((x_ - camera_.cx) / camera_.fx, (y_ - camera_.cy) / camera_.fy, 1);
      rates =
          hebbsim::gaze::head_rates(world, joints_, eye.linear().col(2),
                                    eye.linear() * ray.normalized(), gain_, dead_zone_, max_speed_);
    }
    hebbsim::World& head = ctx.edit_world();
    for (size_t j = 0; j < joints_.size(); ++j)
      head.command_velocity(joints_[j], rates[static_cast<long>(j)]);
  }

  // The blob's bounding box on the camera's image.
  void draw_overlay(hebbsim::Overlay& overlay) const override {
    if (!seen_) return;
    hebbsim::Overlay::Box box;
    box.camera = camera_.name;
    box.x0 = box_.x, box.y0 = box_.y, box.x1 = box_.x + box_.width, box.y1 = box_.y + box_.height;
    box.outline = {1, 1, 0, 1};
    box.labels = {{"blob", {1, 1, 0, 1}}};
    overlay.boxes.push_back(box);
  }

 private:
  static std::vector<hebbsim::Channel> channels() {
    return {{"x", -1, 1e4, 0, "px"},
            {"y", -1, 1e4, 0, "px"},
            {"area", 0, 1e8, 0, "px"},
            {"seen", 0, 1, 0, ""}};
  }
  // x, y of the centroid (-1 when nothing is seen), its area, seen.
  std::vector<double> blob() const {
    return seen_ ? std::vector<double>{x_, y_, static_cast<double>(area_), 1}
                 : std::vector<double>{-1, -1, 0, 0};
  }

  void find_blob(const hebbsim::Image& image) {
    // cv::Mat needs a non-const pointer; the image is only read.
    const cv::Mat rgb(image.height, image.width, CV_8UC3,
                      const_cast<std::uint8_t*>(image.rgb.data()));
    cv::cvtColor(rgb, hsv_, cv::COLOR_RGB2HSV);
    if (hue_min_ <= hue_max_) {
      cv::inRange(hsv_, cv::Scalar(hue_min_, low_[0], low_[1]),
                  cv::Scalar(hue_max_, high_[0], high_[1]), mask_);
    } else {  // wraps around 180: [hue_min, 179] or [0, hue_max]
      cv::inRange(hsv_, cv::Scalar(hue_min_, low_[0], low_[1]), cv::Scalar(179, high_[0], high_[1]),
                  mask_);
      cv::inRange(hsv_, cv::Scalar(0, low_[0], low_[1]), cv::Scalar(hue_max_, high_[0], high_[1]),
                  wrapped_);
      cv::bitwise_or(mask_, wrapped_, mask_);
    }
    const int labels = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8);
    int best = 0, best_area = 0;
    for (int l = 1; l < labels; ++l) {
      const int area = stats_.at<int>(l, cv::CC_STAT_AREA);
      // Equal areas: the one nearer the top left, whatever the labelling order.
      const bool first =
          area == best_area && best > 0 &&
          std::make_pair(centroids_.at<double>(l, 1), centroids_.at<double>(l, 0)) <
              std::make_pair(centroids_.at<double>(best, 1), centroids_.at<double>(best, 0));
      if (area > best_area || first) best = l, best_area = area;
    }
    seen_ = best > 0 && best_area >= min_area_;
    if (!seen_) return;
    x_ = centroids_.at<double>(best, 0);
    y_ = centroids_.at<double>(best, 1);
    area_ = best_area;
    box_ = {stats_.at<int>(best, cv::CC_STAT_LEFT), stats_.at<int>(best, cv::CC_STAT_TOP),
            stats_.at<int>(best, cv::CC_STAT_WIDTH), stats_.at<int>(best, cv::CC_STAT_HEIGHT)};
  }

  hebbsim::CameraSpec camera_;
  std::vector<int> joints_;
  int hue_min_ = 0, hue_max_ = 0, min_area_ = 1;
  std::array<int, 2> low_{}, high_{};  // saturation, value
  double gain_ = 0, max_speed_ = 0, dead_zone_ = 0;
  std::string signal_;
  // The latest blob.
  bool seen_ = false;
  double x_ = -1, y_ = -1;
  int area_ = 0;
  cv::Rect box_;
  // Buffers kept between ticks.
  cv::Mat hsv_, mask_, wrapped_, labels_, stats_, centroids_;
};

}  // namespace

HEBBSIM_PLUGIN(ColorGaze, Actuator, "color_gaze",
               "turns the neck and eyes so that the largest blob of a colour (HSV range, red by "
               "default) stays at the image centre");
