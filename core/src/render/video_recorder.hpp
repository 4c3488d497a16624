// `hebbsim run --video FILE`: records chosen attempts as they run, one frame per control
// tick (so the video plays in real time): third-person view, eye view with what plugins
// draw on it, and the teacher's HUD (Fig. 4).
#pragma once

#include <memory>
#include <set>
#include <string>

#include "render/video.hpp"
#include "runner.hpp"

namespace hebbsim {

struct VideoOptions {
  std::string path;
  std::set<int> attempts;  // attempt numbers over the run; empty: every attempt
  std::string third_person = "overview";
  std::string eye = "left_eye";
  double hold_s = 1.0;  // the last frame, with the outcome, is held this long
};

// "all", or a list of numbers and ranges: "0,3,40-43", each below `attempts` (the run's).
// Throws std::invalid_argument.
std::set<int> parse_attempt_list(const std::string& text, int attempts);

class VideoRecorder : public RunObserver {
 public:
  VideoRecorder(VideoOptions options, double fps);
  void on_control_tick(const TickView& view) override;
  void on_attempt_end(const AttemptResult& result, SimWorld* world) override;
  int frames() const { return writer_.frames(); }
  // The run completed: the video is renamed into place (until then it is NAME.partial.EXT).
  void finish() { writer_.close(); }

 private:
  bool wanted(int attempt) const;
  const Image& frame(SimWorld& world, const AttemptInfo& attempt, const Overlay& overlay,
                     std::optional<bool> success);

  VideoOptions options_;
  double fps_;
  VideoWriter writer_;
  Image eye_, frame_;
};

}  // namespace hebbsim
