// Video frames of an experiment, like the teacher's view in the paper (Fig. 4): a
// third-person view, the eye image with its pixel-counter regions, and a HUD strip (who
// acts, timer, RMSE of the predicted joint velocities, attempt, outcome). Plus PNG and
// video file output through OpenCV.
#pragma once

#include <hebbsim/plugin.hpp>
#include <hebbsim/world.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/pixel_counts.hpp"

namespace hebbsim {

struct Hud {
  double time_s = 0;        // since the attempt began
  double time_limit_s = 0;  // > 0: drawn as a progress bar
  double takeover_s = -1;   // >= 0: marked on the bar
  Actor actor = Actor::Teacher;
  bool stopped = false;         // the robot stopped itself
  double rmse = -1;             // deg/s, RMSE of the 6 predicted joint velocities; < 0: none
  int attempt = 0;              // over the whole run, from 0 (drawn from 1)
  std::string phase;            // "train", "test_4s", ...
  int phase_attempt = 0;        // inside the phase, from 0
  std::optional<bool> success;  // unknown while the attempt runs
};

// The HUD of an attempt as the scheduler describes it.
Hud make_hud(const AttemptInfo& attempt, double rmse, std::optional<bool> success = {});

// [third person | eye view with counters, enlarged 2x] above a HUD strip. Frames from the
// same image sizes have the same size (even width and height, as encoders want). `counts`
// are the counter values of `eye` (PixelCounter::count); empty: only the outlines.
Image compose_frame(const Image& third_person, const Image& eye, const PixelCounter& counter,
                    const std::vector<double>& counts, const Hud& hud);

// Appends frames to a video file: mp4v for .mp4/.m4v/.mov, MJPG for .avi. The size is the
// first frame's; later frames must match.
class VideoWriter {
 public:
  VideoWriter(std::string path, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const Image& frame);  // throws when the file cannot be opened or sizes differ
  void close();                    // flush and close; also done by the destructor
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  double fps_;
  int frames_ = 0;
};

// PNG (or any format OpenCV knows from the extension). Throws on failure.
void write_image(const std::string& path, const Image& image);
Image read_image(const std::string& path);  // throws when it cannot be read

}  // namespace hebbsim
