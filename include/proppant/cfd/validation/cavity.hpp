#pragma once
/// \file
/// Lid-driven cavity benchmark helpers: the centreline profiles of a unit-cavity run, their
/// extrema, and the maximum error against a tabulated reference line.
///
/// The unit cavity has walls at 0 and 1 in x and y and a lid y = 1 moving at +x (speed U, the
/// profiles are returned in units of U). On the MAC grid of an even cell count the vertical
/// centreline x = 0.5 is a row of u faces and the horizontal centreline y = 0.5 a row of v faces,
/// so the profiles are face values at the cell-centre abscissae: no interpolation across the
/// line. The wall values (u = 0 at y = 0, u = U at the lid, v = 0 at both side walls) close each
/// profile, so references near a wall are bracketed.
///
/// References shipped with the tests (tests/cfd/data): Ghia, Ghia & Shin (1982) Tables I, II;
/// Marchi, Suero & Araki (2009) Table 6 (Re = 100, grid-converged, error <= 1.1e-7); Botella &
/// Peyret (1998) extrema (Re = 100).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/incompressible_flow.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/rheology/newtonian.hpp"

namespace proppant::cfd::validation {

/// The face conditions of the unit cavity: no-slip walls, the lid y = 1 moving at +x with
/// `lid_speed` [m/s], z periodic (one cell: a 2D flow).
inline BoxBoundary unit_cavity_boundary(double lid_speed = 1.0) {
  require_positive("unit_cavity_boundary", "lid_speed", lid_speed);
  BoxBoundary bc;
  bc.set_axis(0, NoSlipWall{});
  bc.set(Face::y_low, NoSlipWall{});
  bc.set(Face::y_high, MovingWall{Vec3(lid_speed, 0.0, 0.0)});
  return bc;
}

/// The unit lid-driven cavity on n x n x 1 cells at Reynolds number re = rho U L / eta (L = 1 m,
/// U = lid_speed, rho = params.density), Newtonian, at rest.
/// Advection: the advection policy (advection.hpp).
template <AdvectionScheme Advection = CentralAdvection>
IncompressibleFlow<rheology::Newtonian, NoTurbulence, Advection> make_unit_cavity(Index n, double re,
                                                                                  FlowParams params = {},
                                                                                  double lid_speed = 1.0) {
  if (n < 2 || n % 2 != 0)
    throw_invalid("make_unit_cavity", "n", static_cast<double>(n),
                  "{2, 4, 6, ...} (even, so that x = 0.5 is a face)");
  require_positive("make_unit_cavity", "re", re);
  const MacGrid grid({n, n, 1}, Vec3(1.0, 1.0, 1.0 / static_cast<double>(n)));
  return IncompressibleFlow<rheology::Newtonian, NoTurbulence, Advection>(
      grid, unit_cavity_boundary(lid_speed), rheology::Newtonian({params.density * lid_speed / re}), params);
}

/// A profile along one centreline: abscissa s (y for u, x for v) ascending, and the value.
struct Profile {
  std::vector<double> s;
  std::vector<double> value;
};

/// u on x = 0.5 and v on y = 0.5, in units of the lid speed, walls included.
struct CavityCentrelines {
  Profile u_vertical;
  Profile v_horizontal;
};

/// The centrelines of a unit-cavity flow on an n x n (x 1) MAC grid with n even.
template <class Flow>
CavityCentrelines cavity_centrelines(const Flow& flow, double lid_speed = 1.0) {
  const auto& g = flow.grid();
  const Index n = g.cells(0);
  if (n < 2 || n % 2 != 0 || g.cells(1) != n)
    throw_invalid("cavity_centrelines", "cells per side", static_cast<double>(n),
                  "{2, 4, 6, ...} on a square grid");
  require_positive("cavity_centrelines", "lid_speed", lid_speed);
  const Index m = n / 2;
  CavityCentrelines c;
  c.u_vertical.s.push_back(0.0), c.u_vertical.value.push_back(0.0);
  c.v_horizontal.s.push_back(0.0), c.v_horizontal.value.push_back(0.0);
  for (Index j = 0; j < n; ++j) {
    c.u_vertical.s.push_back(g.cell_centre(0, j, 0)[1]);
    c.u_vertical.value.push_back(flow.velocity(0)(m, j, 0) / lid_speed);
  }
  for (Index i = 0; i < n; ++i) {
    c.v_horizontal.s.push_back(g.cell_centre(i, 0, 0)[0]);
    c.v_horizontal.value.push_back(flow.velocity(1)(i, m, 0) / lid_speed);
  }
  c.u_vertical.s.push_back(1.0), c.u_vertical.value.push_back(1.0);
  c.v_horizontal.s.push_back(1.0), c.v_horizontal.value.push_back(0.0);
  return c;
}

/// Linear interpolation of the profile at s (clamped to its end values outside [s0, s_last]).
inline double interpolate(const Profile& p, double s) {
  if (p.s.size() < 2) throw InvalidParameter("validation::interpolate: profile has fewer than 2 points");
  if (s <= p.s.front()) return p.value.front();
  if (s >= p.s.back()) return p.value.back();
  const auto it = std::upper_bound(p.s.begin(), p.s.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - p.s.begin());
  const double w = (s - p.s[i - 1]) / (p.s[i] - p.s[i - 1]);
  return p.value[i - 1] + w * (p.value[i] - p.value[i - 1]);
}

/// Result of comparing a profile with a reference table.
struct LineError {
  double max_abs = 0.0;  ///< max |ours - reference| over the stations used
  double at = 0.0;       ///< the station of that maximum
  std::size_t stations = 0;
};

/// Max |profile(s_k) - ref_k| over the reference stations, leaving out those within 1e-6 of any
/// entry of `skip` (documented misprints).
inline LineError max_error(const Profile& ours, const std::vector<double>& ref_s,
                           const std::vector<double>& ref_value, const std::vector<double>& skip = {}) {
  if (ref_s.size() != ref_value.size())
    throw InvalidParameter("validation::max_error: reference stations and values differ in length");
  LineError e;
  for (std::size_t k = 0; k < ref_s.size(); ++k) {
    if (std::any_of(skip.begin(), skip.end(), [&](double x) { return std::abs(x - ref_s[k]) < 1e-6; }))
      continue;
    const double d = std::abs(interpolate(ours, ref_s[k]) - ref_value[k]);
    if (!(d <= e.max_abs)) e.max_abs = d, e.at = ref_s[k];  // NaN propagates
    ++e.stations;
  }
  return e;
}

/// An extremum of a profile: the parabola through the extreme sample and its two neighbours.
struct Extremum {
  double position = 0.0;
  double value = 0.0;
};

/// The interior minimum (`minimum` true) or maximum of the profile, refined by a parabola.
inline Extremum profile_extremum(const Profile& p, bool minimum) {
  const std::size_t n = p.s.size();
  if (n < 3) throw InvalidParameter("validation::profile_extremum: profile has fewer than 3 points");
  std::size_t k = 1;
  for (std::size_t i = 1; i + 1 < n; ++i)
    if (minimum ? p.value[i] < p.value[k] : p.value[i] > p.value[k]) k = i;
  const double x0 = p.s[k - 1], x1 = p.s[k], x2 = p.s[k + 1];
  const double y0 = p.value[k - 1], y1 = p.value[k], y2 = p.value[k + 1];
  // Newton form: y = y0 + d1 (x - x0) + d2 (x - x0)(x - x1).
  const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
  const double d2 = (d12 - d01) / (x2 - x0);
  if (d2 == 0.0) return {x1, y1};
  const double xe = 0.5 * (x0 + x1) - d01 / (2.0 * d2);
  return {xe, y0 + d01 * (xe - x0) + d2 * (xe - x0) * (xe - x1)};
}

}  // namespace proppant::cfd::validation
