// The inner loops of Eq. 2 and Eq. 3 over rows of W[afferent][efferent]. Built for
// several instruction sets (chosen at load time); each element is computed with one
// multiply and one add in the same order everywhere (no fused multiply-add), so results
// are bit-identical whichever variant runs.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

#include "population_code.hpp"

namespace hebbsim::networks {

// Rows of W are padded to a multiple of 16 floats (one 64-byte cache line) and the buffers
// are 64-byte aligned, so the vector loops run without split loads or remainder.
constexpr int kRowAlign = 16;
inline int padded(int n) { return (n + kRowAlign - 1) / kRowAlign * kRowAlign; }

template <class T>
struct CacheAligned {
  using value_type = T;
  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)));
  }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U>
  bool operator==(const CacheAligned<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const CacheAligned<U>&) const {
    return false;
  }
};
using WeightBuffer = std::vector<Weight, CacheAligned<Weight>>;

// Preconditions of all three: n is a multiple of kRowAlign; y, w, row, err are 64-byte
// aligned (WeightBuffer) and so is every row start w + j * n.
//
// y[0..n) += sum over active a of a.value * W[a.index][0..n), rows in the given order.
void accumulate_rows(Weight* y, const Weight* w, int n, const Active* active, std::size_t count);
// The same over every row j of a dense u[0..rows).
void accumulate_dense(Weight* y, const Weight* w, int n, const Weight* u, int rows);
// Both at once for rows with a pending learning update: for each active a (row j),
// W[j] += scale[j] * err, then y += a.value * W[j] with the updated row. Bit-identical to
// add_scaled on each row followed by accumulate_rows.
void update_and_accumulate_rows(Weight* y, Weight* w, int n, const Active* active,
                                std::size_t count, const Weight* scale, const Weight* err);
// W[row][0..n) += scale * err[0..n).
void add_scaled(Weight* row, int n, Weight scale, const Weight* err);

}  // namespace hebbsim::networks
