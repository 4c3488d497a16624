#include "npy.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>

namespace hebbsim::networks {

namespace {

constexpr char kMagic[] = "\x93NUMPY";

bool little_endian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

}  // namespace

void write_npy(const std::string& path, std::size_t rows, std::size_t cols, const float* data) {
  if (!little_endian()) throw std::runtime_error("write_npy: big-endian hosts are not supported");
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                       std::to_string(rows) + ", " + std::to_string(cols) + "), }";
  // magic (6) + version (2) + length (2) + header + '\n' is padded to a multiple of 64.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.write(kMagic, 6);
  const unsigned char version[2] = {1, 0};
  out.write(reinterpret_cast<const char*>(version), 2);
  const std::uint16_t length = static_cast<std::uint16_t>(header.size());
  const unsigned char length_le[2] = {static_cast<unsigned char>(length & 0xff),
                                      static_cast<unsigned char>(length >> 8)};
  out.write(reinterpret_cast<const char*>(length_le), 2);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(data),
            static_cast<std::streamsize>(rows * cols * sizeof(float)));
  if (!out) throw std::runtime_error("error writing " + path);
}

NpyMatrix read_npy(const std::string& path) {
  if (!little_endian()) throw std::runtime_error("read_npy: big-endian hosts are not supported");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read weights file " + path);
  char magic[6];
  unsigned char version[2];
  in.read(magic, 6);
  in.read(reinterpret_cast<char*>(version), 2);
  if (!in || std::memcmp(magic, kMagic, 6) != 0)
    throw std::runtime_error(path + " is not a .npy file");
  std::size_t length = 0;
  if (version[0] == 1) {
    unsigned char b[2];
    in.read(reinterpret_cast<char*>(b), 2);
    length = b[0] | (b[1] << 8);
  } else if (version[0] == 2 || version[0] == 3) {
    unsigned char b[4];
    in.read(reinterpret_cast<char*>(b), 4);
    length = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::size_t>(b[3]) << 24);
  } else {
    throw std::runtime_error(path + ": unsupported .npy version " + std::to_string(version[0]));
  }
  std::string header(length, '\0');
  in.read(header.data(), static_cast<std::streamsize>(length));
  if (!in) throw std::runtime_error(path + ": truncated .npy header");
  const auto want = [&](const std::string& pattern, const std::string& what) {
    std::smatch m;
    if (!std::regex_search(header, m, std::regex(pattern)))
      throw std::runtime_error(path + ": " + what + " (header: " + header + ")");
    return m;
  };
  want(R"('descr'\s*:\s*'<f4')", "expected dtype '<f4' (float32, little-endian)");
  want(R"('fortran_order'\s*:\s*False)", "expected C order (fortran_order False)");
  const std::smatch shape =
      want(R"('shape'\s*:\s*\(\s*(\d+)\s*,\s*(\d+)\s*,?\s*\))", "expected a 2-D shape");
  NpyMatrix m;
  m.rows = std::stoull(shape[1].str());
  m.cols = std::stoull(shape[2].str());
  m.data.resize(m.rows * m.cols);
  in.read(reinterpret_cast<char*>(m.data.data()),
          static_cast<std::streamsize>(m.data.size() * sizeof(float)));
  if (!in) throw std::runtime_error(path + ": fewer data than its shape says");
  if (in.peek() != std::char_traits<char>::eof())
    throw std::runtime_error(path + ": more data than its shape says");
  return m;
}

}  // namespace hebbsim::networks
