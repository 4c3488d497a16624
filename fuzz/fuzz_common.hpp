// What the harnesses share: the input cut into parts (files, options) at a marker line,
// each part written into this process's scratch directory.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace hebbsim::fuzz {

inline std::vector<std::string> parts(const uint8_t* data, size_t size, size_t count) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string marker = "\n--8<--\n";
  std::vector<std::string> out;
  size_t at = 0;
  while (out.size() + 1 < count) {
    const size_t next = text.find(marker, at);
    if (next == std::string::npos) break;
    out.push_back(text.substr(at, next - at));
    at = next + marker.size();
  }
  out.push_back(text.substr(at));
  out.resize(count);
  return out;
}

inline std::string scratch() {
  static const std::string dir = [] {
    const std::string d = std::filesystem::temp_directory_path().string() + "/hebbsim_fuzz_" +
                          std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string put(const std::string& name, const std::string& bytes) {
  const std::string path = scratch() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

}  // namespace hebbsim::fuzz
