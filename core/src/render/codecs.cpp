// libhebbsim_codecs: see codecs.hpp.
#include "render/codecs.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "render/image_cv.hpp"

namespace hebbsim {
namespace {

class CvVideo : public VideoSink {
 public:
  CvVideo(const std::string& path, double fps, int width, int height) {
    const std::string ext = path.substr(path.find_last_of('.') + 1);
    const int fourcc = ext == "avi" ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                                    : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
    if (!writer_.open(path, cv::CAP_FFMPEG, fourcc, fps, cv::Size(width, height), true))
      throw std::runtime_error("cannot open video " + path + " for writing");
  }
  void write(const Image& frame) override {
    cv::cvtColor(as_mat(frame), bgr_, cv::COLOR_RGB2BGR);
    writer_.write(bgr_);
  }

 private:
  cv::VideoWriter writer_;
  cv::Mat bgr_;
};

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

VideoSink* open_video(const std::string& path, double fps, int width, int height) {
  return new CvVideo(path, fps, width, height);
}

const Codecs kCodecs{write_image, read_image, open_video};

}  // namespace
}  // namespace hebbsim

extern "C" __attribute__((visibility("default"))) const hebbsim::Codecs* hebbsim_codecs() {
  return &hebbsim::kCodecs;
}
