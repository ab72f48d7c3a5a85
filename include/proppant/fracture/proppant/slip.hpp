#pragma once
/// \file
/// Horizontal proppant slip in fracture-scale transport: the ratio h = <u_p> / <u_f> of the
/// mean proppant to the mean fluid velocity along the fracture plane, as a compile-time policy.
///
/// Models.
///     NoSlip:      h = 1 (proppant convected with the fluid; "without h" in section 5.3.1)
///     BlytonSlip:  h = max(0, h(c, d/W)) of eq. (5.2) (CFD-DEM correlation, chapter 3)
/// Clamping. (5.2) as printed gives h = (1 - c) 21.45 (1 - d/W), zero at d = W and negative for
/// d > W (a particle wider than the slot); BlytonSlip evaluates it with d/W clipped to 1, so h >= 0.
/// The transport engine never asks for d/W > 1/lambda_b anyway: an edge narrower than
/// lambda_b d (lambda_b >= 1) is bridged and carries no proppant (see transport.hpp).
/// Validity: c in [0, 0.63), d/W in [0, 1]; (5.2) was fitted for Newtonian slot flow, d/W <= 0.95.
/// Units: dimensionless. Reference: the dissertation, eq. (5.2) and section 5.3.1; Blyton, Gala &
/// Sharma, SPE 174973 (2015).

#include <algorithm>
#include <concepts>
#include <string_view>

#include "proppant/correlations/slip.hpp"

namespace proppant::fracture {

/// A slip model gives h(c, d/W) >= 0 for c in [0, c_max] and d/W in [0, 1].
template <class S>
concept SlipModel = requires(const S s, double c, double d_over_w) {
  // The name that appears in reports and file headers.
  { S::name() } -> std::convertible_to<std::string_view>;
  // The velocity ratio <u_p>/<u_f> the proppant flux is built from.
  { s.ratio(c, d_over_w) } -> std::convertible_to<double>;
};

/// h = 1: proppant moves with the fluid along the fracture (the conventional model).
struct NoSlip {
  static constexpr std::string_view name() { return "no slip"; }
  double ratio(double /*concentration*/, double /*diameter_over_width*/) const { return 1.0; }
};

/// h = max(0, h(c, min(d/W, 1))) of eq. (5.2).
struct BlytonSlip {
  static constexpr std::string_view name() { return "h(c,d/W) (5.2)"; }
  double ratio(double concentration, double diameter_over_width) const {
    return std::max(0.0, correlations::slip_ratio(concentration, std::min(diameter_over_width, 1.0)));
  }
};

}  // namespace proppant::fracture
