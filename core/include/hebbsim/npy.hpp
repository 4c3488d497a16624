// NumPy .npy files (format 1.0) of 2-D little-endian float32 C-order arrays: what the
// networks save their weights as, and what the report reads. Save -> load is bit-exact.
#pragma once

#include <cstddef>
#include <hebbsim/export.hpp>
#include <string>
#include <vector>

namespace hebbsim {

struct NpyMatrix {
  std::size_t rows = 0, cols = 0;
  std::vector<float> data;  // rows * cols, row-major
  float at(std::size_t r, std::size_t c) const { return data[r * cols + c]; }
};

// Refuses non-finite elements; written whole or not at all (files.hpp).
HEBBSIM_API void write_npy(const std::string& path, std::size_t rows, std::size_t cols,
                           const float* data);
// Throws std::runtime_error naming the file unless it is exactly what write_npy writes: a
// 2-D '<f4' C-order array, finite, with as many bytes as its shape says.
HEBBSIM_API NpyMatrix read_npy(const std::string& path);
HEBBSIM_API NpyMatrix parse_npy(const std::string& bytes, const std::string& name);

}  // namespace hebbsim
