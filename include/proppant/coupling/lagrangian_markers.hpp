#pragma once
/// \file
/// Lagrangian surface markers of a sphere for the direct-forcing immersed boundary.
///
/// Model: N markers on a sphere of radius R_L = R - r_d h, retracted into the particle by r_d
/// cells (Breugem 2012, J. Comput. Phys. 231:4469-4498: r_d = 0.3 makes the effective radius
/// of the diffuse boundary match R). Each marker stands for the volume Delta V = V_shell / N
/// of the shell R_L - h/2 <= r <= R_L + h/2, and N = round(V_shell / h^3), about one marker per
/// h^2 of surface: V_shell = 4 pi [(R_L + h/2)^3 - (R_L - h/2)^3] / 3 = 4 pi h (R_L^2 + h^2 / 12).
/// Without retraction (r_d = 0) this is Uhlmann's (2005) count floor(4 pi (R/h)^2) up to the
/// h^2/12 term: 805 markers at D/h = 16 and 51 at D/h = 4, against his 804 and 50.
/// Placement: the generalised spiral of Saff & Kuijlaars (1997, Math. Intelligencer 19:5-11),
/// as IAMReX places its markers: H_k = -1 + 2k/(N-1), theta_k = acos(H_k),
/// phi_k = phi_{k-1} + 3.809 / sqrt(N (1 - H_k^2)) (phi = 0 at the poles), which spaces the
/// points nearly evenly. Units: m, m^3.

#include <cmath>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::coupling {

/// The markers of one sphere, as unit directions from its centre.
struct MarkerShell {
  std::vector<Vec3> direction;  ///< unit vectors n_l; marker l sits at x_p + marker_radius n_l [-]
  double marker_radius = 0.0;   ///< R_L = R - r_d h [m]
  double marker_volume = 0.0;   ///< Delta V_l, equal for all markers [m^3]
  Index count() const { return static_cast<Index>(direction.size()); }
};

/// Build the markers of a sphere of `radius` [m] on a grid of spacing `h` [m], retracted by
/// `retraction` cells. Throws InvalidParameter for a non-positive radius or spacing, a
/// retraction outside [0, 1] or a shell whose inner radius would not be positive.
inline MarkerShell make_marker_shell(double radius, double h, double retraction = 0.3) {
  require_positive("make_marker_shell", "radius", radius);
  require_positive("make_marker_shell", "spacing", h);
  require_in_range("make_marker_shell", "retraction", retraction, 0.0, 1.0);
  const double rl = radius - retraction * h;
  if (!(rl - 0.5 * h > 0.0))
    throw_invalid(
        "make_marker_shell", "radius / spacing", radius / h,
        "(" + proppant::detail::format_value(retraction + 0.5) + ", inf) (the marker shell needs R_L > h/2)");
  MarkerShell s;
  s.marker_radius = rl;
  const double shell = 4.0 * pi * h * (rl * rl + h * h / 12.0);
  const auto n = static_cast<Index>(std::lround(shell / (h * h * h)));
  s.marker_volume = shell / static_cast<double>(n);
  s.direction.reserve(static_cast<std::size_t>(n));
  double phi = 0.0;
  for (Index k = 0; k < n; ++k) {
    const double hk = n > 1 ? -1.0 + 2.0 * static_cast<double>(k) / static_cast<double>(n - 1) : 0.0;
    const double st2 = 1.0 - hk * hk;
    if (k == 0 || k == n - 1 || st2 <= 0.0) {
      phi = 0.0;
    } else {
      phi += 3.809 / std::sqrt(static_cast<double>(n) * st2);
    }
    const double st = std::sqrt(std::max(0.0, st2));
    s.direction.emplace_back(st * std::cos(phi), st * std::sin(phi), hk);
  }
  return s;
}

}  // namespace proppant::coupling
