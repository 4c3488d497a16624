#include "render/video.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "render/image_cv.hpp"

namespace hebbsim {
namespace {

constexpr int kHudHeight = 96;
constexpr int kEyeScale = 2;
constexpr double kRmseFullScale = 10.0;  // deg/s at the end of the RMSE bar

// All colours RGB (the Mats here hold RGB, see image_cv.hpp).
const cv::Scalar kHudBackground(28, 30, 34);
const cv::Scalar kText(235, 235, 235);
const cv::Scalar kDim(140, 140, 150);
const cv::Scalar kTeacherColour(70, 140, 255);
const cv::Scalar kRobotColour(255, 160, 40);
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

void draw_hud(cv::Mat& strip, const Hud& hud) {
  strip.setTo(kHudBackground);
  const int w = strip.cols;
  // Left: attempt and phase, who acts, outcome.
  text(strip, "attempt " + std::to_string(hud.attempt + 1), 12, 30, 0.8, kText, 2);
  if (!hud.phase.empty())
    text(strip, hud.phase + " #" + std::to_string(hud.phase_attempt + 1), 12, 60, 0.6, kDim);
  int x = 220;
  const bool robot = hud.actor == Actor::Robot;
  x = badge(strip, robot ? (hud.stopped ? "ROBOT (stopped)" : "ROBOT") : "TEACHER", x, 36,
            robot ? kRobotColour : kTeacherColour);
  if (hud.success) {
    badge(strip, *hud.success ? "SUCCESS" : "FAILED", x, 36,
          *hud.success ? kSuccessColour : kFailureColour);
  }

  // Right: the timer on top (as in the paper's Fig. 4), the RMSE below.
  const int right = w - 12;
  const std::string timer = format("%.1f s", hud.time_s);
  int baseline = 0;
  const cv::Size timer_size = cv::getTextSize(timer, cv::FONT_HERSHEY_SIMPLEX, 0.9, 2, &baseline);
  text(strip, timer, right - timer_size.width, 32, 0.9, kText, 2);
  const int bar_x = std::max(12, w / 2 - 40), bar_w = right - timer_size.width - 16 - bar_x;
  if (hud.time_limit_s > 0 && bar_w > 20) {
    const double fraction = std::clamp(hud.time_s / hud.time_limit_s, 0.0, 1.0);
    cv::rectangle(strip, cv::Rect(bar_x, 16, bar_w, 14), kDim, 1);
    cv::rectangle(strip, cv::Rect(bar_x, 16, static_cast<int>(bar_w * fraction), 14),
                  robot ? kRobotColour : kTeacherColour, cv::FILLED);
    if (hud.takeover_s >= 0 && hud.takeover_s <= hud.time_limit_s) {
      const int tx = bar_x + static_cast<int>(bar_w * hud.takeover_s / hud.time_limit_s);
      cv::line(strip, cv::Point(tx, 12), cv::Point(tx, 34), kText, 2);
    }
  }
  const std::string rmse =
      hud.rmse >= 0 ? format("RMSE %.2f deg/s", hud.rmse) : std::string("RMSE -");
  const cv::Size rmse_size = cv::getTextSize(rmse, cv::FONT_HERSHEY_SIMPLEX, 0.6, 1, &baseline);
  text(strip, rmse, right - rmse_size.width, 76, 0.6, kText);
  if (hud.rmse >= 0 && bar_w > 20) {
    const double fraction = std::clamp(hud.rmse / kRmseFullScale, 0.0, 1.0);
    const int rmse_bar_w = right - rmse_size.width - 16 - bar_x;
    cv::rectangle(strip, cv::Rect(bar_x, 62, rmse_bar_w, 14), kDim, 1);
    const cv::Scalar colour = fraction < 0.3   ? kSuccessColour
                              : fraction < 0.6 ? cv::Scalar(230, 200, 40)
                                               : kFailureColour;
    cv::rectangle(strip, cv::Rect(bar_x, 62, static_cast<int>(rmse_bar_w * fraction), 14), colour,
                  cv::FILLED);
  }
}

int even(int n) { return n + (n & 1); }

}  // namespace

Hud make_hud(const AttemptInfo& attempt, double rmse, std::optional<bool> success) {
  Hud hud;
  hud.time_s = attempt.time_s;
  hud.time_limit_s = attempt.time_limit_s;
  hud.takeover_s = attempt.takeover_s;
  hud.actor = attempt.actor;
  hud.stopped = attempt.stopped;
  hud.rmse = rmse;
  hud.attempt = attempt.number;
  hud.phase = attempt.phase;
  hud.phase_attempt = attempt.index;
  hud.success = success;
  return hud;
}

Image compose_frame(const Image& third_person, const Image& eye, const PixelCounter& counter,
                    const std::vector<double>& counts, const Hud& hud) {
  const Image eye_view = draw_counters(
      eye, counter, counts.empty() ? std::vector<double>(counter.size(), 0.0) : counts, kEyeScale);
  const int top = std::max(third_person.height, eye_view.height);
  const int width = even(third_person.width + eye_view.width);
  const int height = even(top + kHudHeight);
  cv::Mat frame(height, width, CV_8UC3, kHudBackground);
  as_mat(third_person).copyTo(frame(cv::Rect(0, 0, third_person.width, third_person.height)));
  as_mat(eye_view).copyTo(frame(cv::Rect(third_person.width, 0, eye_view.width, eye_view.height)));
  text(frame, "left eye", third_person.width + 8, eye_view.height - 10, 0.5, kText);
  cv::Mat strip = frame(cv::Rect(0, top, width, height - top));
  draw_hud(strip, hud);
  return from_mat(frame);
}

struct VideoWriter::Impl {
  cv::VideoWriter writer;
  cv::Size size;
  cv::Mat bgr;
};

VideoWriter::VideoWriter(std::string path, double fps)
    : impl_(std::make_unique<Impl>()), path_(std::move(path)), fps_(fps) {
  if (!(fps > 0)) throw std::invalid_argument("video frame rate must be positive");
}

VideoWriter::~VideoWriter() { close(); }

void VideoWriter::write(const Image& frame) {
  const cv::Size size(frame.width, frame.height);
  if (!impl_->writer.isOpened()) {
    if (frames_ > 0) throw std::runtime_error("video " + path_ + " is closed");
    const std::string ext = path_.substr(path_.find_last_of('.') + 1);
    const int fourcc = ext == "avi" ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                                    : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    if (!impl_->writer.open(path_, cv::CAP_FFMPEG, fourcc, fps_, size, true))
      throw std::runtime_error("cannot open video " + path_ + " for writing");
    impl_->size = size;
  } else if (size != impl_->size) {
    throw std::invalid_argument("video " + path_ + ": frame " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " after " +
                                std::to_string(impl_->size.width) + "x" +
                                std::to_string(impl_->size.height));
  }
  cv::cvtColor(as_mat(frame), impl_->bgr, cv::COLOR_RGB2BGR);
  impl_->writer.write(impl_->bgr);
  ++frames_;
}

void VideoWriter::close() {
  if (impl_ && impl_->writer.isOpened()) impl_->writer.release();
}

void write_image(const std::string& path, const Image& image) {
  cv::Mat bgr;
  cv::cvtColor(as_mat(image), bgr, cv::COLOR_RGB2BGR);
  bool written = false;
  try {
    written = cv::imwrite(path, bgr);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write image " + path + ": " + e.what());
  }
  if (!written) throw std::runtime_error("cannot write image " + path);
}

Image read_image(const std::string& path) {
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error("cannot read image " + path);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return from_mat(rgb);
}

}  // namespace hebbsim
