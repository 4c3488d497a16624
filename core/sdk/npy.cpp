#include <cstdint>
#include <cstring>
#include <fstream>
#include <hebbsim/npy.hpp>
#include <regex>
#include <stdexcept>

namespace hebbsim {

namespace {
constexpr char kMagic[] = "\x93NUMPY";
}

void write_npy(const std::string& path, std::size_t rows, std::size_t cols, const float* data) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                       std::to_string(rows) + ", " + std::to_string(cols) + "), }";
  // Magic (6) + version (2) + header length (2) + header, padded with spaces to a multiple
  // of 64 and ended by a newline, as the format asks.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.write(kMagic, 6);
  const char version[2] = {1, 0};
  out.write(version, 2);
  const std::uint16_t len = static_cast<std::uint16_t>(header.size());
  const char len_le[2] = {static_cast<char>(len & 0xff), static_cast<char>(len >> 8)};
  out.write(len_le, 2);
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(reinterpret_cast<const char*>(data),
            static_cast<std::streamsize>(rows * cols * sizeof(float)));
  if (!out) throw std::runtime_error("cannot write " + path);
}

NpyMatrix read_npy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  char magic[6], version[2], len_le[2];
  in.read(magic, 6).read(version, 2).read(len_le, 2);
  if (!in || std::memcmp(magic, kMagic, 6) != 0)
    throw std::runtime_error(path + " is not a .npy file");
  if (version[0] != 1) throw std::runtime_error(path + ": only .npy format 1.0 is read");
  const std::size_t len =
      static_cast<unsigned char>(len_le[0]) | (static_cast<unsigned char>(len_le[1]) << 8);
  std::string header(len, '\0');
  in.read(header.data(), static_cast<std::streamsize>(len));
  std::smatch m;
  if (header.find("'descr': '<f4'") == std::string::npos ||
      header.find("'fortran_order': False") == std::string::npos ||
      !std::regex_search(header, m, std::regex(R"('shape': \((\d+), (\d+)\))")))
    throw std::runtime_error(
        path + ": expected a 2-D little-endian float32 C-order array, header " + header);
  NpyMatrix out;
  out.rows = std::stoul(m[1]);
  out.cols = std::stoul(m[2]);
  out.data.resize(out.rows * out.cols);
  in.read(reinterpret_cast<char*>(out.data.data()),
          static_cast<std::streamsize>(out.data.size() * sizeof(float)));
  if (!in) throw std::runtime_error(path + ": shorter than its shape says");
  return out;
}

}  // namespace hebbsim
