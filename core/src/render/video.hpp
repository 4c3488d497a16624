// Pictures of an experiment: video frames like the teacher's view in the paper (Fig. 4) —
// a third-person view, the eye image with what plugins draw on it (the pixel-counter
// regions), and a HUD strip (attempt, timer, the plugins' badges and gauges, outcome) —
// images with overlays, and PNG and video file output through OpenCV.
#pragma once

#include <hebbsim/overlay.hpp>
#include <hebbsim/plugin.hpp>
#include <hebbsim/world.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hebbsim {

struct Hud {
  double time_s = 0;                   // since the attempt began
  double time_limit_s = 0;             // > 0: drawn as a progress bar
  double takeover_s = -1;              // >= 0: marked on the bar
  int attempt = 0;                     // over the whole run, from 0 (drawn as in attempts.csv)
  std::string phase;                   // "train", "test_4s", ...
  int phase_attempt = 0;               // inside the phase, from 0
  std::optional<bool> success;         // unknown while the attempt runs
  std::vector<Overlay::Badge> badges;  // from the plugins (who acts, ...)
  std::vector<Overlay::Gauge> gauges;  // from the plugins (the prediction error, ...)
  // What the teaching window adds for the person (empty or 0 in videos):
  int numbered_from = 0;  // the first attempt's number: 1 as the console counts
  std::string target;     // what the attempt asks for, shown below the badges
  std::string reason;     // why it ended, beside the target
  std::string keys;       // the key legend, along the bottom
};

// The HUD of an attempt as the scheduler describes it, with the plugins' rows.
Hud make_hud(const AttemptInfo& attempt, const Overlay& overlay, std::optional<bool> success = {});

// `image` enlarged `scale` times with the overlay's boxes drawn on it: those of `camera`,
// or all of them when `camera` is empty.
Image draw_overlay_boxes(const Image& image, const Overlay& overlay, const std::string& camera,
                         int scale);

// [third person | eye view with its overlay boxes, enlarged 2x] above a HUD strip. Frames
// from the same image sizes have the same size (even width and height, as encoders want).
// The result goes into `frame`, reusing its memory (no allocation from the second on).
void compose_frame(const Image& third_person, const Image& eye, const std::string& eye_camera,
                   const Overlay& overlay, const Hud& hud, Image& frame);

// Appends frames to a video file: mp4v for .mp4/.m4v/.mov, MJPG for .avi. The size is the
// first frame's; later frames must match. Frames go to NAME.partial.EXT (the encoder picks
// the container from the extension); close() flushes it to the disk and renames it to the
// path, so the path only ever holds a whole video. Destroyed without close() (a run that
// failed), the partial file stays under its temporary name for a look and the path keeps
// what it had.
class VideoWriter {
 public:
  VideoWriter(std::string path, double fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const Image& frame);  // throws when the file cannot be opened or sizes differ
  void close();                    // flush, close, rename to path(); throws FileError
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }
  const std::string& partial_path() const { return partial_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_, partial_;
  double fps_;
  int frames_ = 0;
};

// A ConfigError unless `path` names a video VideoWriter can write (by its extension).
void check_video_path(const std::string& path);

// PNG (or any format OpenCV knows from the extension). Throws on failure.
void write_image(const std::string& path, const Image& image);
Image read_image(const std::string& path);  // throws when it cannot be read

}  // namespace hebbsim
