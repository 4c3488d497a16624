// hebbsim::Image <-> cv::Mat (CV_8UC3 in RGB order, not OpenCV's usual BGR) for the
// drawing code in this folder.
#pragma once

#include <hebbsim/world.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace hebbsim {

// A header over the image's pixels (no copy); valid while the image is unchanged.
inline cv::Mat as_mat(const Image& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
}

inline Image from_mat(const cv::Mat& rgb) {
  CV_Assert(rgb.type() == CV_8UC3);
  Image image;
  image.width = rgb.cols;
  image.height = rgb.rows;
  image.rgb.resize(3 * static_cast<size_t>(rgb.cols) * rgb.rows);
  cv::Mat pixels(rgb.rows, rgb.cols, CV_8UC3, image.rgb.data());
  rgb.copyTo(pixels);  // same size and type: writes into image.rgb
  return image;
}

}  // namespace hebbsim
