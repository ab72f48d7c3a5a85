#pragma once
/// \file
/// Face reconstruction of the proppant concentration for the finite-volume transport scheme, as
/// a compile-time policy: the value c_f at an edge from the donor (upwind) cell's concentration,
/// those of its upwind and downwind neighbours along the flow direction, and the edge's Courant
/// number nu = u_p dt_sub / h of the explicit sub-step.
///
/// Schemes.
///     DonorCell:       c_f = c_D                                   (first-order upwind)
///     Muscl<Limiter>:  c_f = c_D + (1 - nu) s_D / 2,  s_D = Limiter(c_D - c_U, c_W - c_D)
///                      (limited piecewise-linear reconstruction, time-centred over the sub-step:
///                      the MUSCL-Hancock face value of van Leer (1979) for linear advection, i.e.
///                      the flux-limited second-order upwind scheme of Sweby (1984); with forward
///                      Euler alone, c_D + s_D / 2, the scheme would stay first order in time)
/// with U the cell upwind of the donor and W the cell downwind of it (the receiver). Limiters:
///     MinMod:  s = 0 if ab <= 0, else sign(a) min(|a|, |b|)
///     VanLeer: s = 0 if ab <= 0, else 2ab / (a + b)
/// Both limited slopes satisfy 0 <= s/b <= 2 and 0 <= s/a <= 2, so for 0 <= nu <= 1 c_f lies
/// between c_D and c_W (no new extrema) and c_f <= 2 c_D: an empty donor (c_D = 0) sends nothing.
/// Where a neighbour is missing (grid boundary, or outside the fracture) the slope is zero. Both
/// limiters lie in Sweby's second-order TVD region, so the scheme is TVD in one dimension for
/// nu <= 1 (Sweby, SIAM J. Numer. Anal. 21 (1984) 995); the engine's default Courant number is 1/2.
/// Units: concentrations [-].

#include <algorithm>
#include <cmath>
#include <concepts>
#include <string_view>

namespace proppant::fracture {

/// A reconstruction gives the face concentration from (upwind, donor, downwind) values.
template <class R>
concept Reconstruction = requires(double cu, double cd, double cw, double nu) {
  // The name that appears in reports and file headers.
  { R::name() } -> std::convertible_to<std::string_view>;
  // The face value c_f [-] of the edge between the donor and the downwind cell at Courant number nu.
  { R::face(cu, cd, cw, nu) } -> std::convertible_to<double>;
  // Whether the scheme reads the upwind neighbour (a second-order stencil).
  { R::second_order } -> std::convertible_to<bool>;
};

/// First-order donor-cell upwind.
struct DonorCell {
  static constexpr bool second_order = false;
  static constexpr std::string_view name() { return "donor cell"; }
  static double face(double /*upwind*/, double donor, double /*downwind*/, double /*courant*/) {
    return donor;
  }
};

/// The minmod limiter (the most dissipative TVD limiter).
struct MinMod {
  static constexpr std::string_view name() { return "minmod"; }
  static double slope(double a, double b) {
    if (a * b <= 0.0) return 0.0;
    return a > 0.0 ? std::min(a, b) : std::max(a, b);
  }
};

/// Van Leer's harmonic limiter (smooth, second order away from extrema).
struct VanLeer {
  static constexpr std::string_view name() { return "van Leer"; }
  static double slope(double a, double b) {
    if (a * b <= 0.0) return 0.0;
    return 2.0 * a * b / (a + b);
  }
};

/// A slope limiter takes the two one-sided differences and returns the limited slope.
template <class L>
concept SlopeLimiter = requires(double a, double b) {
  { L::name() } -> std::convertible_to<std::string_view>;
  { L::slope(a, b) } -> std::convertible_to<double>;
};

/// Limited piecewise-linear (MUSCL) reconstruction.
template <SlopeLimiter Limiter>
struct Muscl {
  static constexpr bool second_order = true;
  static constexpr std::string_view name() { return Limiter::name(); }
  static double face(double upwind, double donor, double downwind, double courant) {
    return donor + 0.5 * (1.0 - courant) * Limiter::slope(donor - upwind, downwind - donor);
  }
};

}  // namespace proppant::fracture
