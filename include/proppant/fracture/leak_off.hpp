#pragma once
/// \file
/// Carter leak-off (Howard & Fast 1957; (5.7)'s q_L): each face of the fracture loses fluid at
/// the rate C_L / (t - t0)^(1/2) from the time t0 the front reached that point. With C' = 2 C_L
/// the volume a cell of area a loses over [t, t + dt] is (PyFrac, time_step_solution.py)
///   L = 2 C' ((t + dt - t0)^(1/2) - (t - t0)^(1/2)) a,   (t - t0) clipped at 0,
/// each cell with its own exposure time t0 (its arrival time). In a tip cell the arrival time
/// varies across the cell: a point at distance s behind a front moving at V was reached at
/// t + dt - s/V, so the cell integral (front.hpp) of the profile (s/V)^(1/2) - (s/V - dt)^(1/2)
/// gives the volume: T(d) = (4/15) m (d/V)^(5/2) V^2 (and the same at d - V dt), strip form
/// (2/3) (d/V)^(3/2) V. A tip cell whose front does not move leaks at the exposure of its mid
/// point, times its filled area (PyFrac's leak_off_stagnant_tip).
/// Units: C_L [m/s^(1/2)], t [s], volumes [m^3].

#include <cmath>

#include "proppant/fracture/front.hpp"

namespace proppant::fracture {

/// Channel cell: volume leaked over [t, t + dt] with arrival time t0 (both faces, Cp = 2 C_L).
inline double carter_volume(double Cp, double t, double dt, double t0, double area) {
  if (Cp <= 0.0) return 0.0;
  const double before = std::max(t - t0, 0.0);
  return 2.0 * Cp * (std::sqrt(before + dt) - std::sqrt(before)) * area;
}

/// Tip cell whose front moved at V > 0 during the step ending at t + dt.
inline double carter_volume_moving_tip(const Mesh& mesh, const FrontCell& f, double Cp, double V, double dt) {
  if (Cp <= 0.0) return 0.0;
  const double Vdt = V * dt;
  auto tri = [V, Vdt](double d, double m) {
    const double now = std::pow(d / V, 2.5), before = d > Vdt ? std::pow((d - Vdt) / V, 2.5) : 0.0;
    return (4.0 / 15.0) * m * V * V * (now - before);
  };
  auto strip = [V, Vdt](double d) {
    const double now = std::pow(d / V, 1.5), before = d > Vdt ? std::pow((d - Vdt) / V, 1.5) : 0.0;
    return (2.0 / 3.0) * V * (now - before);
  };
  return 2.0 * Cp * cell_integral(mesh, f, {tri, strip});
}

/// Tip cell whose front did not move: the exposure of the point midway between the zero vertex
/// (reached at vertex_arrival) and the front, over its filled area.
inline double carter_volume_stagnant_tip(const Mesh& mesh, const FrontCell& f, double Cp, double t_end,
                                         double dt, double vertex_arrival) {
  if (Cp <= 0.0) return 0.0;
  const double since = t_end - 0.5 * (t_end + vertex_arrival);
  const double before = std::max(since - dt, 0.0);
  return 2.0 * Cp * (std::sqrt(std::max(since, 0.0)) - std::sqrt(before)) * f.fill * mesh.cell_area();
}

}  // namespace proppant::fracture
