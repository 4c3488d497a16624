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

// Images are encoded and decoded in memory: the runtime reads and writes their files
// through its doors (hebbsim/files.hpp).
struct Codecs {
  std::string (*encode_image)(const std::string& extension, const Image& image);  // ".png"
  Image (*decode_image)(const std::string& bytes);
  // mp4v for .mp4/.m4v/.mov, MJPG for .avi; throws when the file cannot be opened.
  VideoSink* (*open_video)(const std::string& path, double fps, int width, int height);
};

const Codecs& codecs();  // loads the library on first use

}  // namespace hebbsim
