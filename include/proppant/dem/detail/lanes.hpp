#pragma once
/// \file
/// Internal: the lane types over which the DEM contact formulas are written once. Include
/// proppant/dem/simulation.hpp instead.
///
/// A lane type L is either `double` (one contact at a time) or, where the target has SSE2,
/// `Sse2` (two contacts, one per 128-bit lane). The formulas use only +, -, *, /, unary minus,
/// lane_sqrt, lane_abs, comparisons giving a mask, lane_select and lane_any. Every Sse2
/// operation is the IEEE operation of the scalar expression (SSE2 has no fused multiply-add),
/// so a formula instantiated with Sse2 gives, lane by lane, the bits of its `double`
/// instantiation as long as the compiler does not fuse a scalar a * b + c into one FMA: the
/// x86-64 baseline has no FMA instruction; a build for a target that has one (-march=haswell
/// and later) with GCC's default -ffp-contract=fast may differ in the last bit.

#include <cmath>
#include <cstddef>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

/// Inline a hot-loop body into its loop (GCC and Clang otherwise keep the two-lane block as a
/// call with its lanes passed through memory).
#if defined(__GNUC__)
#define PROPPANT_DEM_INLINE inline __attribute__((always_inline))
#else
#define PROPPANT_DEM_INLINE inline
#endif

namespace proppant::dem::detail {

// ---- double: one contact -------------------------------------------------------------------
inline double lane_sqrt(double a) { return std::sqrt(a); }
inline double lane_abs(double a) { return std::abs(a); }
inline double lane_select(bool m, double a, double b) { return m ? a : b; }
inline bool lane_any(bool m) { return m; }
inline double lane_broadcast(double a, double) { return a; }

/// Number of contacts in a lane.
template <class L>
inline constexpr std::size_t lane_width = 1;

/// Load one value per lane from p[0 .. width).
inline double lane_load(const double* const* p, double) { return *p[0]; }
/// Store one value per lane to p[0 .. width).
inline void lane_store(double a, double* const* p) { *p[0] = a; }
/// Write the lanes to out[0 .. width).
inline void lane_extract(double a, double* out) { out[0] = a; }
/// Bit q set when lane q of the mask is true.
inline int lane_bits(bool m) { return m ? 1 : 0; }

#if defined(__SSE2__)
// ---- Sse2: two contacts --------------------------------------------------------------------
/// Two doubles in one SSE2 register; the operators are the lane-wise IEEE operations.
struct Sse2 {
  __m128d v;
};
/// The comparison mask of two lanes (all bits set where true).
struct Sse2Mask {
  __m128d v;
};

template <>
inline constexpr std::size_t lane_width<Sse2> = 2;

inline Sse2 operator+(Sse2 a, Sse2 b) { return {_mm_add_pd(a.v, b.v)}; }
inline Sse2 operator-(Sse2 a, Sse2 b) { return {_mm_sub_pd(a.v, b.v)}; }
inline Sse2 operator*(Sse2 a, Sse2 b) { return {_mm_mul_pd(a.v, b.v)}; }
inline Sse2 operator/(Sse2 a, Sse2 b) { return {_mm_div_pd(a.v, b.v)}; }
inline Sse2 operator-(Sse2 a) { return {_mm_xor_pd(a.v, _mm_set1_pd(-0.0))}; }
// A scalar operand is broadcast: the same IEEE operation as the scalar expression.
inline Sse2 operator+(double a, Sse2 b) { return {_mm_add_pd(_mm_set1_pd(a), b.v)}; }
inline Sse2 operator*(double a, Sse2 b) { return {_mm_mul_pd(_mm_set1_pd(a), b.v)}; }
inline Sse2 operator*(Sse2 a, double b) { return {_mm_mul_pd(a.v, _mm_set1_pd(b))}; }
inline Sse2 operator/(Sse2 a, double b) { return {_mm_div_pd(a.v, _mm_set1_pd(b))}; }
inline Sse2 operator/(double a, Sse2 b) { return {_mm_div_pd(_mm_set1_pd(a), b.v)}; }
inline Sse2 operator-(Sse2 a, double b) { return {_mm_sub_pd(a.v, _mm_set1_pd(b))}; }
inline Sse2Mask operator>(Sse2 a, Sse2 b) { return {_mm_cmpgt_pd(a.v, b.v)}; }
inline Sse2Mask operator<(Sse2 a, double b) { return {_mm_cmplt_pd(a.v, _mm_set1_pd(b))}; }
inline Sse2Mask operator>(Sse2 a, double b) { return {_mm_cmpgt_pd(a.v, _mm_set1_pd(b))}; }

inline Sse2 lane_sqrt(Sse2 a) { return {_mm_sqrt_pd(a.v)}; }
inline Sse2 lane_abs(Sse2 a) { return {_mm_andnot_pd(_mm_set1_pd(-0.0), a.v)}; }
inline Sse2 lane_select(Sse2Mask m, Sse2 a, Sse2 b) {
  return {_mm_or_pd(_mm_and_pd(m.v, a.v), _mm_andnot_pd(m.v, b.v))};
}
inline Sse2 lane_select(Sse2Mask m, double a, Sse2 b) { return lane_select(m, Sse2{_mm_set1_pd(a)}, b); }
inline bool lane_any(Sse2Mask m) { return _mm_movemask_pd(m.v) != 0; }
inline int lane_bits(Sse2Mask m) { return _mm_movemask_pd(m.v); }
inline Sse2 lane_broadcast(double a, Sse2) { return {_mm_set1_pd(a)}; }
inline Sse2 lane_load(const double* const* p, Sse2) { return {_mm_loadh_pd(_mm_load_sd(p[0]), p[1])}; }
inline void lane_store(Sse2 a, double* const* p) {
  _mm_storel_pd(p[0], a.v);
  _mm_storeh_pd(p[1], a.v);
}
inline void lane_extract(Sse2 a, double* out) { _mm_storeu_pd(out, a.v); }
#endif

/// lane_load / lane_broadcast for a lane type named explicitly: load<L>(p), splat<L>(a).
template <class L>
L load(const double* const* p) {
  return lane_load(p, L{});
}
template <class L>
L splat(double a) {
  return lane_broadcast(a, L{});
}

}  // namespace proppant::dem::detail
