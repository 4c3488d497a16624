// Red, green and blue pixel counts of the left-eye image over small and large regions (the
// paper's 54 vision sensors, Table I), published as the bus signal "pixels"; its regions
// drawn on the eye in videos; and, at chosen attempts and times, a PNG of the eye image
// with the regions and their counts (Fig. 16). Region layout and colour rule:
// hebbsim/pixel_counter.hpp, docs/vision.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <hebbsim/pixel_counter.hpp>
#include <hebbsim/plugin.hpp>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

using hebbsim::ParamSpec;
using hebbsim::ParamType;

class PixelCounters : public hebbsim::Plugin {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs = {
        {"camera", ParamType::String, "left_eye", "the scene camera whose image is counted"},
        {"signal", ParamType::String, "pixels", "bus signal to publish on"},
        {"small_range", ParamType::Doubles, "[120, 1600]", "min and max of a small counter (px)"},
        ParamSpec{"small_neurons", ParamType::Int, "20", "population size of a small counter"}.in(
            1, 10000),
        {"large_range", ParamType::Doubles, "[400, 3200]", "min and max of a large counter (px)"},
        ParamSpec{"large_neurons", ParamType::Int, "20", "population size of a large counter"}.in(
            1, 10000),
        ParamSpec{"snapshot_attempts", ParamType::Doubles, "[0]",
                  "attempt numbers (over the run, from 0) at which to write counter views; [] for "
                  "none"}
            .in(0, 1e9),
        ParamSpec{"snapshot_times", ParamType::Doubles, "[0, 2, 4]",
                  "seconds into those attempts at which a view is written"}
            .at_least(0),
        ParamSpec{"snapshot_scale", ParamType::Int, "2",
                  "enlargement of the eye image in the views"}
            .in(1, 8),
    };
    for (ParamSpec& spec : hebbsim::pixel_counter_parameters()) specs.push_back(spec);
    return specs;
  }

  void configure(const hebbsim::Params& params, hebbsim::Context& ctx) override {
    camera_ = params.get_string("camera");
    signal_ = params.get_string("signal");
    for (const char* key : {"small_range", "large_range"}) {
      const std::vector<double> range = params.get_doubles(key);
      if (range.size() != 2 || !(range[0] < range[1]))
        params.fail(key, "expected [min, max], min < max");
    }
    for (double a : params.get_doubles("snapshot_attempts")) {
      if (a != std::floor(a))
        params.fail("snapshot_attempts", "attempt numbers are whole numbers from 0");
      snapshot_attempts_.insert(static_cast<int>(a));
    }
    snapshot_times_ = params.get_doubles("snapshot_times");
    for (size_t i = 0; i < snapshot_times_.size(); ++i)
      if (i > 0 && snapshot_times_[i] <= snapshot_times_[i - 1])
        params.fail("snapshot_times", "expected increasing times from 0");
    snapshot_scale_ = static_cast<int>(params.get_int("snapshot_scale"));

    const hebbsim::CameraSpec* spec = nullptr;
    std::string there;
    for (const hebbsim::CameraSpec& c : ctx.world().cameras()) {
      if (c.name == camera_) spec = &c;
      there += " " + c.name;
    }
    if (!spec)
      params.fail("camera", "no camera '" + camera_ + "' in the scene (there are:" + there + ")");
    counter_ = std::make_unique<hebbsim::PixelCounter>(
        hebbsim::make_pixel_counter(params, spec->width, spec->height));
    const std::vector<std::string> names = counter_->names();
    const auto& regions = counter_->regions();
    for (int i = 0; i < counter_->size(); ++i) {
      const bool small = regions[i % regions.size()].small;
      const std::vector<double> range = params.get_doubles(small ? "small_range" : "large_range");
      const int neurons =
          static_cast<int>(params.get_int(small ? "small_neurons" : "large_neurons"));
      channels_.push_back({names[i], range[0], range[1], neurons, "px"});
    }
    ctx.publishes(signal_, params.where("signal"), channels_);
  }

  void start(hebbsim::Context& ctx) override {
    counter_->count(ctx.world().render_coloured(camera_, counter_->rule()), counts_);
    ctx.bus().publish(signal_, {channels_, counts_});
  }

  void begin_attempt(hebbsim::Context&) override { next_snapshot_ = 0; }

  void step(hebbsim::Context& ctx) override {
    // One snapshot per listed time, at the first step at or after it: the whole image then;
    // otherwise the counters need only its coloured pixels.
    const hebbsim::AttemptInfo& attempt = ctx.attempt();
    bool due = false;
    if (snapshot_attempts_.count(attempt.number)) {
      while (next_snapshot_ < snapshot_times_.size() &&
             snapshot_times_[next_snapshot_] <= attempt.time_s + 1e-9) {
        ++next_snapshot_;
        due = true;
      }
    }
    const hebbsim::Image& image =
        due ? ctx.world().render(camera_) : ctx.world().render_coloured(camera_, counter_->rule());
    counter_->count(image, counts_);
    ctx.bus().set(signal_, counts_);
    if (!due) return;
    char name[96];
    std::snprintf(name, sizeof name, "%s_attempt%03d_t%05.2fs.png", ctx.instance().c_str(),
                  attempt.number, attempt.time_s);
    hebbsim::Overlay view;
    hebbsim::add_counter_boxes(view, camera_, *counter_, counts_);
    ctx.save_image(name, image, view, snapshot_scale_);
    snapshots_.push_back(name);
  }

  // The report's Fig. 16: the first views it wrote.
  void finish(hebbsim::Context& ctx) override {
    if (snapshots_.empty()) return;
    hebbsim::Figure f;
    f.name = "fig16_counters";
    f.caption = "Fig. 16: the " + camera_ +
                " image with the pixel-counter regions and their counts (" +
                std::to_string(std::min<size_t>(3, snapshots_.size())) + " of the views " +
                ctx.instance() + " wrote)";
    f.images.assign(snapshots_.begin(),
                    snapshots_.begin() + std::min<size_t>(3, snapshots_.size()));
    ctx.add_figure(f);
  }

  // The regions and their latest counts on the camera's image.
  void draw_overlay(hebbsim::Overlay& overlay) const override {
    hebbsim::add_counter_boxes(overlay, camera_, *counter_, counts_);
  }

 private:
  std::string camera_, signal_;
  std::set<int> snapshot_attempts_;
  std::vector<std::string> snapshots_;  // the views written, in order
  std::vector<double> snapshot_times_;
  size_t next_snapshot_ = 0;
  int snapshot_scale_ = 2;
  std::unique_ptr<hebbsim::PixelCounter> counter_;
  std::vector<hebbsim::Channel> channels_;
  std::vector<double> counts_;
};

}  // namespace

HEBBSIM_PLUGIN(PixelCounters, Sensor, "pixel_counters",
               "red, green and blue pixel counts of the eye image in 8 small and 10 large regions");
