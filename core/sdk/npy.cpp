#include <cmath>
#include <cstdint>
#include <cstring>
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>
#include <hebbsim/npy.hpp>
#include <regex>
#include <stdexcept>

namespace hebbsim {

namespace {
constexpr char kMagic[] = "\x93NUMPY";
constexpr std::size_t kPreamble = 10;  // magic (6), version (2), header length (2)
}  // namespace

void write_npy(const std::string& path, std::size_t rows, std::size_t cols, const float* data) {
  for (std::size_t i = 0; i < rows * cols; ++i)
    if (!std::isfinite(data[i]))
      throw std::runtime_error("will not write " + path + ": element " + std::to_string(i) +
                               " is " + std::to_string(data[i]) + ", not a finite number");
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                       std::to_string(rows) + ", " + std::to_string(cols) + "), }";
  // Header padded with spaces to a multiple of 64 and ended by a newline, as the format asks.
  const std::size_t unpadded = kPreamble + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string bytes(kMagic, 6);
  bytes += '\x01';  // version 1.0
  bytes += '\x00';
  const std::uint16_t len = static_cast<std::uint16_t>(header.size());
  bytes += static_cast<char>(len & 0xff);
  bytes += static_cast<char>(len >> 8);
  bytes += header;
  bytes.append(reinterpret_cast<const char*>(data), rows * cols * sizeof(float));
  write_file_atomically(path, bytes);  // a failed save keeps the weights that were there
}

NpyMatrix parse_npy(const std::string& bytes, const std::string& name) {
  // A file that is not hebbsim's weights is bad input (exit 2), located at the file.
  auto fail = [&](const std::string& why) { throw ConfigError({name, 0, 0}, why); };
  if (bytes.size() < kPreamble || std::memcmp(bytes.data(), kMagic, 6) != 0)
    fail("is not a .npy file");
  if (bytes[6] != 1) fail("only .npy format 1.0 is read");
  const std::size_t len = static_cast<unsigned char>(bytes[8]) |
                          (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
  if (bytes.size() < kPreamble + len) fail("ends inside its header");
  const std::string header = bytes.substr(kPreamble, len);
  // Exactly the header write_npy writes, up to spacing: nothing else is guessed at.
  std::smatch m;
  if (!std::regex_match(
          header, m,
          std::regex(
              R"(\{'descr': '<f4', 'fortran_order': False, 'shape': \((\d{1,9}), (\d{1,9})\), \} *\n)")))
    fail("expected a 2-D little-endian float32 C-order array, header " + header);
  NpyMatrix out;
  out.rows = std::stoul(m[1]);
  out.cols = std::stoul(m[2]);
  const std::size_t data = bytes.size() - kPreamble - len;
  const std::size_t want = out.rows * out.cols * sizeof(float);  // < 2^62: 9 digits each
  if (data != want)
    fail(std::to_string(data) + " bytes of data, its shape (" + std::to_string(out.rows) + ", " +
         std::to_string(out.cols) + ") says " + std::to_string(want) +
         (data < want ? " (cut short)" : " (trailing bytes)"));
  out.data.resize(out.rows * out.cols);
  std::memcpy(out.data.data(), bytes.data() + kPreamble + len, want);
  for (std::size_t i = 0; i < out.data.size(); ++i)
    if (!std::isfinite(out.data[i]))
      fail("element " + std::to_string(i) + " (row " + std::to_string(i / out.cols) + ", column " +
           std::to_string(i % out.cols) + ") is not a finite number");
  return out;
}

NpyMatrix read_npy(const std::string& path) {
  return parse_npy(read_file(path, std::size_t(4) << 30), path);
}

}  // namespace hebbsim
