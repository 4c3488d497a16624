// OpenCV's image and video codecs (imgcodecs, videoio and what they pull in: FFmpeg, GDAL,
// ...), in libhebbsim_codecs, loaded when a process first reads or writes an image or a
// video (module.hpp): they cost more to load than a short run takes to set up.
#pragma once

#include <hebbsim/world.hpp>
#include <string>

namespace hebbsim {

class VideoSink {
 public:
  virtual ~VideoSink() = default;
  virtual void write(const Image& frame) = 0;  // of the size it was opened with
};

struct Codecs {
  void (*write_image)(const std::string& path, const Image& image);
  Image (*read_image)(const std::string& path);
  // mp4v for .mp4/.m4v/.mov, MJPG for .avi; throws when the file cannot be opened.
  VideoSink* (*open_video)(const std::string& path, double fps, int width, int height);
};

const Codecs& codecs();  // loads the library on first use

}  // namespace hebbsim
