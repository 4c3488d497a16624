// NumPy .npy files (format version 1.0) of a 2-D little-endian float32 C-order array:
// a header we write ourselves, then the raw data, so save -> load is bit-exact.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hebbsim::networks {

struct NpyMatrix {
  std::size_t rows = 0, cols = 0;
  std::vector<float> data;  // rows * cols, row-major
};

void write_npy(const std::string& path, std::size_t rows, std::size_t cols, const float* data);
// Throws std::runtime_error naming the file when it is not a 2-D '<f4' C-order array.
NpyMatrix read_npy(const std::string& path);

}  // namespace hebbsim::networks
