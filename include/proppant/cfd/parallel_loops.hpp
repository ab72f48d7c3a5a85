#pragma once
/// \file
/// Threaded versions of FaceLayout's loops for the engine's element-wise passes (no reduction,
/// each index written by one thread only, so the result is bitwise the serial one): OpenMP over
/// the (k, j) rows when the code is compiled with OpenMP (-fopenmp) and threads > 1; the serial
/// loop otherwise. f has the same signature as in FaceLayout's loop.

#include <array>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/core/types.hpp"

#if defined(_OPENMP)
#define PROPPANT_OMP_ROWS _Pragma("omp parallel for collapse(2) schedule(static) num_threads(threads)")
#else
#define PROPPANT_OMP_ROWS
#endif

namespace proppant::cfd {

/// Whether this build can run the engine's loops on several threads.
inline constexpr bool openmp_available() {
#if defined(_OPENMP)
  return true;
#else
  return false;
#endif
}

/// FaceLayout::for_active on `threads` threads. f(q).
template <class F>
void parallel_active(const FaceLayout& L, int c, int threads, F&& f) {
  if (threads <= 1) return L.for_active(c, f);
  std::array<Index, 3> lo{0, 0, 0};
  const std::array<Index, 3> hi{L.n(0), L.n(1), L.n(2)};
  if (!L.periodic(c)) lo[c] = 1;
  const bool masked = L.masked();
  PROPPANT_OMP_ROWS
  for (Index k = lo[2]; k < hi[2]; ++k)
    for (Index j = lo[1]; j < hi[1]; ++j) {
      const Index row = L.linear(0, j, k);
      for (Index i = lo[0]; i < hi[0]; ++i)
        if (!masked || L.flag(c, row + i) == FaceFlag::active) f(row + i);
    }
}

/// The rows of active c faces of an unmasked layout on `threads` threads: f(q0, n), the faces
/// q0 .. q0 + n - 1 of one x row (the row kernels of stencils.hpp).
template <class F>
void parallel_rows(const FaceLayout& L, int c, int threads, F&& f) {
  std::array<Index, 3> lo{0, 0, 0};
  const std::array<Index, 3> hi{L.n(0), L.n(1), L.n(2)};
  if (!L.periodic(c)) lo[c] = 1;
  const Index n = hi[0] - lo[0];
  if (threads <= 1) {
    for (Index k = lo[2]; k < hi[2]; ++k)
      for (Index j = lo[1]; j < hi[1]; ++j) f(L.linear(lo[0], j, k), n);
    return;
  }
  PROPPANT_OMP_ROWS
  for (Index k = lo[2]; k < hi[2]; ++k)
    for (Index j = lo[1]; j < hi[1]; ++j) f(L.linear(lo[0], j, k), n);
}

/// FaceLayout::for_faces on `threads` threads. f(i, j, k, q).
template <class F>
void parallel_faces(const FaceLayout& L, int c, bool include_dup, int threads, F&& f) {
  if (threads <= 1) return L.for_faces(c, include_dup, f);
  std::array<Index, 3> hi{L.n(0), L.n(1), L.n(2)};
  if (!L.periodic(c) || include_dup) hi[c] += 1;
  PROPPANT_OMP_ROWS
  for (Index k = 0; k < hi[2]; ++k)
    for (Index j = 0; j < hi[1]; ++j)
      for (Index i = 0; i < hi[0]; ++i) f(i, j, k, L.linear(i, j, k));
}

/// FaceLayout::for_cells on `threads` threads. f(i, j, k, q).
template <class F>
void parallel_cells(const FaceLayout& L, int threads, F&& f) {
  if (threads <= 1) return L.for_cells(f);
  const Index n0 = L.n(0), n1 = L.n(1), n2 = L.n(2);
  PROPPANT_OMP_ROWS
  for (Index k = 0; k < n2; ++k)
    for (Index j = 0; j < n1; ++j)
      for (Index i = 0; i < n0; ++i) f(i, j, k, L.linear(i, j, k));
}

}  // namespace proppant::cfd
