#include "render/video.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "module.hpp"
#include "render/codecs.hpp"
#include "render/image_cv.hpp"

namespace hebbsim {
namespace {

constexpr int kHudHeight = 96;
constexpr int kEyeScale = 2;

// All colours RGB (the Mats here hold RGB, see image_cv.hpp).
const cv::Scalar kHudBackground(28, 30, 34);
const cv::Scalar kText(235, 235, 235);
const cv::Scalar kDim(140, 140, 150);
const cv::Scalar kSuccessColour(60, 200, 80);
const cv::Scalar kFailureColour(230, 60, 60);

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

void text(cv::Mat& m, const std::string& s, int x, int y, double size, const cv::Scalar& colour,
          int thickness = 1) {
  cv::putText(m, s, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, size, colour, thickness,
              cv::LINE_AA);
}

// A filled label box; returns the x after it.
int badge(cv::Mat& m, const std::string& s, int x, int y, const cv::Scalar& colour) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, 0.7, 2, &baseline);
  cv::rectangle(m, cv::Rect(x, y - size.height - 8, size.width + 16, size.height + 16), colour,
                cv::FILLED);
  text(m, s, x + 8, y, 0.7, cv::Scalar(20, 20, 20), 2);
  return x + size.width + 28;
}

cv::Scalar colour_of(const Rgba& c) {
  return cv::Scalar(std::lround(255 * c[0]), std::lround(255 * c[1]), std::lround(255 * c[2]));
}

void draw_hud(cv::Mat& strip, const Hud& hud) {
  strip.setTo(kHudBackground);
  const int w = strip.cols;
  // Left: attempt and phase, the plugins' badges (who acts), outcome.
  text(strip, "attempt " + std::to_string(hud.attempt + hud.numbered_from), 12, 30, 0.8, kText, 2);
  if (!hud.phase.empty())
    text(strip, hud.phase + " #" + std::to_string(hud.phase_attempt + hud.numbered_from), 12, 60,
         0.6, kDim);
  int x = 220;
  for (const Overlay::Badge& b : hud.badges) x = badge(strip, b.text, x, 36, colour_of(b.colour));
  if (hud.success) {
    badge(strip, *hud.success ? "SUCCESS" : "FAILED", x, 36,
          *hud.success ? kSuccessColour : kFailureColour);
  }
  // Below the badges: the target, and once it has ended why (the outcome stays a moment).
  std::string second = hud.target.empty() ? "" : "target: " + hud.target;
  if (hud.success && !hud.reason.empty()) second += (second.empty() ? "" : "   ") + hud.reason;
  if (!second.empty()) text(strip, second, 220, 70, 0.6, kText);
  if (!hud.keys.empty()) text(strip, hud.keys, 12, 89, 0.42, kDim);

  // Right: the timer on top (as in the paper's Fig. 4), the gauges below (the RMSE).
  const int right = w - 12;
  const std::string timer = format("%.1f s", hud.time_s);
  int baseline = 0;
  const cv::Size timer_size = cv::getTextSize(timer, cv::FONT_HERSHEY_SIMPLEX, 0.9, 2, &baseline);
  text(strip, timer, right - timer_size.width, 32, 0.9, kText, 2);
  const int bar_x = std::max(12, w / 2 - 40), bar_w = right - timer_size.width - 16 - bar_x;
  if (hud.time_limit_s > 0 && bar_w > 20) {
    const double fraction = std::clamp(hud.time_s / hud.time_limit_s, 0.0, 1.0);
    // The bar in the colour of the first badge (who acts), as the badge says it.
    const cv::Scalar fill = hud.badges.empty() ? kText : colour_of(hud.badges.front().colour);
    cv::rectangle(strip, cv::Rect(bar_x, 16, bar_w, 14), kDim, 1);
    cv::rectangle(strip, cv::Rect(bar_x, 16, static_cast<int>(bar_w * fraction), 14), fill,
                  cv::FILLED);
    if (hud.takeover_s >= 0 && hud.takeover_s <= hud.time_limit_s) {
      const int tx = bar_x + static_cast<int>(bar_w * hud.takeover_s / hud.time_limit_s);
      cv::line(strip, cv::Point(tx, 12), cv::Point(tx, 34), kText, 2);
    }
  }
  int y = 76;
  for (const Overlay::Gauge& g : hud.gauges) {
    const cv::Size size = cv::getTextSize(g.text, cv::FONT_HERSHEY_SIMPLEX, 0.6, 1, &baseline);
    text(strip, g.text, right - size.width, y, 0.6, kText);
    const int gauge_w = right - size.width - 16 - bar_x;
    if (g.fraction >= 0 && gauge_w > 20) {
      cv::rectangle(strip, cv::Rect(bar_x, y - 14, gauge_w, 14), kDim, 1);
      cv::rectangle(
          strip,
          cv::Rect(bar_x, y - 14, static_cast<int>(gauge_w * std::clamp(g.fraction, 0.0, 1.0)), 14),
          colour_of(g.colour), cv::FILLED);
    }
    y -= 22;  // further gauges stack upwards, between the timer and the first
  }
}

// Small text with a dark rim, readable on any background (a red count on the red cube).
void outlined_text(cv::Mat& view, const std::string& s, cv::Point at, const cv::Scalar& colour) {
  cv::putText(view, s, at, cv::FONT_HERSHEY_PLAIN, 0.8, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(view, s, at, cv::FONT_HERSHEY_PLAIN, 0.8, colour, 1, cv::LINE_AA);
}

// `image` into `view` (scale times its size), then the boxes of `camera` ("" for all).
void draw_boxes_into(cv::Mat& view, const Image& image, const Overlay& overlay,
                     const std::string& camera, int scale) {
  CV_Assert(view.rows == scale * image.height && view.cols == scale * image.width &&
            view.type() == CV_8UC3);
  cv::resize(as_mat(image), view, view.size(), 0, 0, cv::INTER_NEAREST);  // in place
  constexpr int kLine = 12;  // pixels between label lines
  for (const Overlay::Box& box : overlay.boxes) {
    if (!camera.empty() && box.camera != camera) continue;
    const cv::Scalar outline = colour_of(box.outline);
    cv::rectangle(view, cv::Point(box.x0 * scale, box.y0 * scale),
                  cv::Point(box.x1 * scale - 1, box.y1 * scale - 1), outline, 1);
    const int lines = static_cast<int>(box.labels.size());
    int y = box.labels_at_top ? box.y0 * scale + kLine : box.y1 * scale - 6 - kLine * (lines - 1);
    for (const Overlay::Line& line : box.labels) {
      if (!line.text.empty())
        outlined_text(view, line.text, cv::Point(box.x0 * scale + 3, y), colour_of(line.colour));
      y += kLine;
    }
  }
}

int even(int n) { return n + (n & 1); }

}  // namespace

Hud make_hud(const AttemptInfo& attempt, const Overlay& overlay, std::optional<bool> success) {
  Hud hud;
  hud.time_s = attempt.time_s;
  hud.time_limit_s = attempt.time_limit_s;
  hud.takeover_s = attempt.takeover_s;
  hud.attempt = attempt.number;
  hud.phase = attempt.phase;
  hud.phase_attempt = attempt.index;
  hud.success = success;
  hud.badges = overlay.badges;
  hud.gauges = overlay.gauges;
  return hud;
}

Image draw_overlay_boxes(const Image& image, const Overlay& overlay, const std::string& camera,
                         int scale) {
  Image out;
  out.width = scale * image.width;
  out.height = scale * image.height;
  out.rgb.resize(3 * static_cast<size_t>(out.width) * out.height);
  cv::Mat view = as_mat(out);
  draw_boxes_into(view, image, overlay, camera, scale);
  return out;
}

void compose_frame(const Image& third_person, const Image& eye, const std::string& eye_camera,
                   const Overlay& overlay, const Hud& hud, Image& frame) {
  const int eye_w = kEyeScale * eye.width, eye_h = kEyeScale * eye.height;
  const int top = std::max(third_person.height, eye_h);
  frame.width = even(third_person.width + eye_w);
  frame.height = even(top + kHudHeight);
  frame.rgb.resize(3 * static_cast<size_t>(frame.width) * frame.height);  // kept between frames
  cv::Mat m = as_mat(frame);
  // Fill only what the views leave uncovered: the frame is large and written every tick.
  m(cv::Rect(0, top, frame.width, frame.height - top)).setTo(kHudBackground);
  m(cv::Rect(third_person.width + eye_w, 0, frame.width - third_person.width - eye_w, top))
      .setTo(kHudBackground);
  m(cv::Rect(0, third_person.height, third_person.width, top - third_person.height))
      .setTo(kHudBackground);
  m(cv::Rect(third_person.width, eye_h, eye_w, top - eye_h)).setTo(kHudBackground);
  as_mat(third_person).copyTo(m(cv::Rect(0, 0, third_person.width, third_person.height)));
  cv::Mat eye_view = m(cv::Rect(third_person.width, 0, eye_w, eye_h));
  draw_boxes_into(eye_view, eye, overlay, eye_camera, kEyeScale);
  text(m, eye_camera, third_person.width + 8, eye_h - 10, 0.5, kText);
  cv::Mat strip = m(cv::Rect(0, top, frame.width, frame.height - top));
  draw_hud(strip, hud);
}

const Codecs& codecs() {
  using Get = const Codecs* (*)();
  static const Codecs* loaded =
      reinterpret_cast<Get>(module_symbol("libhebbsim_codecs.so", "hebbsim_codecs"))();
  return *loaded;
}

struct VideoWriter::Impl {
  std::unique_ptr<VideoSink> sink;
  int width = 0, height = 0;
};

VideoWriter::VideoWriter(std::string path, double fps)
    : impl_(std::make_unique<Impl>()), path_(std::move(path)), fps_(fps) {
  if (!(fps > 0)) throw std::invalid_argument("video frame rate must be positive");
  partial_ = staging_path(path_);
}

VideoWriter::~VideoWriter() {
  // Not renamed: without close() the video is not known to be whole.
  if (impl_) impl_->sink.reset();
}

void VideoWriter::write(const Image& frame) {
  if (!impl_->sink) {
    if (frames_ > 0) throw std::runtime_error("video " + path_ + " is closed");
    impl_->sink.reset(codecs().open_video(partial_, fps_, frame.width, frame.height));
    impl_->width = frame.width;
    impl_->height = frame.height;
  } else if (frame.width != impl_->width || frame.height != impl_->height) {
    throw std::invalid_argument("video " + path_ + ": frame " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " after " +
                                std::to_string(impl_->width) + "x" + std::to_string(impl_->height));
  }
  impl_->sink->write(frame);
  ++frames_;
}

void VideoWriter::close() {
  if (!impl_ || !impl_->sink) return;
  impl_->sink.reset();  // the codec finishes the file
  StagedOutput(path_).commit();
}

void check_video_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".mp4" && ext != ".m4v" && ext != ".mov" && ext != ".avi")
    throw ConfigError({"<command line: --video>", 0, 0},
                      "a video is written as .mp4, .m4v, .mov or .avi, not '" + path + "'");
}

void write_image(const std::string& path, const Image& image) {
  write_file_atomically(
      path, codecs().encode_image(std::filesystem::path(path).extension().string(), image));
}

Image read_image(const std::string& path) {
  try {
    return codecs().decode_image(read_file(path, std::size_t(256) << 20));
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError({path, 0, 0}, e.what());
  }
}

}  // namespace hebbsim
