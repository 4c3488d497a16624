// The kernels of Eq. 2 and 3, built per instruction set: see kernels.hpp.
#include "kernels.hpp"

namespace hebbsim::networks {

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define HEBBSIM_MULTIVERSION __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define HEBBSIM_MULTIVERSION
#endif

namespace {

template <class T>
inline T* aligned(T* p) {
  return static_cast<T*>(__builtin_assume_aligned(p, 64));
}

inline void add_row(Weight* __restrict y, const Weight* __restrict row, int n, Weight u) {
  y = aligned(y);
  row = aligned(row);
  for (int i = 0; i < n; ++i) y[i] += u * row[i];
}

// Four rows per pass keep y in registers: y[i] = (((y[i] + u0 r0[i]) + u1 r1[i]) + ...),
// the same sums in the same order as four single-row passes.
inline void add_rows4(Weight* __restrict y, const Weight* __restrict r0,
                      const Weight* __restrict r1, const Weight* __restrict r2,
                      const Weight* __restrict r3, int n, Weight u0, Weight u1, Weight u2,
                      Weight u3) {
  for (int i = 0; i < n; ++i) {
    Weight t = y[i];
    t += u0 * r0[i];
    t += u1 * r1[i];
    t += u2 * r2[i];
    t += u3 * r3[i];
    y[i] = t;
  }
}

inline void update_add_row(Weight* __restrict y, Weight* __restrict row, int n, Weight u, Weight s,
                           const Weight* __restrict err) {
  y = aligned(y);
  row = aligned(row);
  err = aligned(err);
  for (int i = 0; i < n; ++i) {
    const Weight r = row[i] + s * err[i];
    row[i] = r;
    y[i] += u * r;
  }
}

inline void update_add_rows4(Weight* __restrict y, Weight* __restrict r0, Weight* __restrict r1,
                             Weight* __restrict r2, Weight* __restrict r3, int n, const Weight* u,
                             const Weight* s, const Weight* __restrict err) {
  y = aligned(y);
  r0 = aligned(r0);
  r1 = aligned(r1);
  r2 = aligned(r2);
  r3 = aligned(r3);
  err = aligned(err);
  for (int i = 0; i < n; ++i) {
    const Weight e = err[i];
    const Weight w0 = r0[i] + s[0] * e, w1 = r1[i] + s[1] * e, w2 = r2[i] + s[2] * e,
                 w3 = r3[i] + s[3] * e;
    r0[i] = w0;
    r1[i] = w1;
    r2[i] = w2;
    r3[i] = w3;
    Weight t = y[i];
    t += u[0] * w0;
    t += u[1] * w1;
    t += u[2] * w2;
    t += u[3] * w3;
    y[i] = t;
  }
}

}  // namespace

HEBBSIM_MULTIVERSION
void update_and_accumulate_rows(Weight* y, Weight* w, int n, const Active* active,
                                std::size_t count, const Weight* scale, const Weight* err) {
  const auto row = [&](std::size_t a) { return w + static_cast<std::size_t>(active[a].index) * n; };
  std::size_t a = 0;
  for (; a + 4 <= count; a += 4) {
    const Weight u[4] = {active[a].value, active[a + 1].value, active[a + 2].value,
                         active[a + 3].value};
    const Weight s[4] = {scale[active[a].index], scale[active[a + 1].index],
                         scale[active[a + 2].index], scale[active[a + 3].index]};
    update_add_rows4(y, row(a), row(a + 1), row(a + 2), row(a + 3), n, u, s, err);
  }
  for (; a < count; ++a) update_add_row(y, row(a), n, active[a].value, scale[active[a].index], err);
}

HEBBSIM_MULTIVERSION
void accumulate_rows(Weight* y, const Weight* w, int n, const Active* active, std::size_t count) {
  const auto row = [&](std::size_t a) { return w + static_cast<std::size_t>(active[a].index) * n; };
  std::size_t a = 0;
  for (; a + 4 <= count; a += 4)
    add_rows4(y, row(a), row(a + 1), row(a + 2), row(a + 3), n, active[a].value,
              active[a + 1].value, active[a + 2].value, active[a + 3].value);
  for (; a < count; ++a) add_row(y, row(a), n, active[a].value);
}

HEBBSIM_MULTIVERSION
void accumulate_dense(Weight* y, const Weight* w, int n, const Weight* u, int rows) {
  const auto row = [&](int j) { return w + static_cast<std::size_t>(j) * n; };
  int j = 0;
  for (; j + 4 <= rows; j += 4)
    add_rows4(y, row(j), row(j + 1), row(j + 2), row(j + 3), n, u[j], u[j + 1], u[j + 2], u[j + 3]);
  for (; j < rows; ++j) add_row(y, row(j), n, u[j]);
}

HEBBSIM_MULTIVERSION
void add_scaled(Weight* __restrict row, int n, Weight scale, const Weight* __restrict err) {
  row = aligned(row);
  err = aligned(err);
  for (int i = 0; i < n; ++i) row[i] += scale * err[i];
}

}  // namespace hebbsim::networks
