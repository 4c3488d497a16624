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

std::string encode_image(const std::string& extension, const Image& image) {
  cv::Mat bgr;
  cv::cvtColor(as_mat(image), bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> bytes;
  try {
    if (!cv::imencode(extension, bgr, bytes))
      throw std::runtime_error("cannot encode an image as " + extension);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot encode an image as " + extension + ": " + e.what());
  }
  return std::string(bytes.begin(), bytes.end());
}

Image decode_image(const std::string& bytes) {
  const cv::Mat data(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  const cv::Mat bgr = cv::imdecode(data, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error("not an image OpenCV can read");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return from_mat(rgb);
}

VideoSink* open_video(const std::string& path, double fps, int width, int height) {
  return new CvVideo(path, fps, width, height);
}

const Codecs kCodecs{encode_image, decode_image, open_video};

}  // namespace
}  // namespace hebbsim

extern "C" __attribute__((visibility("default"))) const hebbsim::Codecs* hebbsim_codecs() {
  return &hebbsim::kCodecs;
}
