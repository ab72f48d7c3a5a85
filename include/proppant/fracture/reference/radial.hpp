#pragma once
/// \file
/// Reference solutions of a radial (penny-shaped) hydraulic fracture driven at a constant rate Q
/// from a point (verification of the planar simulator, docs/validation.md). Notation of
/// fracture/tip_asymptote.hpp: E' = E/(1-nu^2), K' = (32/pi)^(1/2) K_Ic, mu' = 12 mu, C' = 2 C_L.
///
/// * M vertex (viscosity-storage; Savitski & Detournay 2002, JMPS 50:1263, first-order solution):
///     R = 0.6976 (E' Q^3 t^4 / mu')^(1/9),  w = 0.6976 (mu'^2 Q^3 t / E'^2)^(1/9) Omega(rho),
///     Omega = (1-rho)^(2/3) (1.476181 + 0.934134 rho - 0.023000 rho^2 - 0.198194 rho^3 + 0.207148 rho^4)
///             + 0.237267 ((1 - rho^2)^(1/2) - rho arccos rho),
///     p_net = (E'^2 mu' / t)^(1/3) 0.0931746 [8.81828 + ln(1/rho)
///             - (2.20161 + 0.0195787 rho + 0.171565 rho^2 + 0.103558 rho^3) / (1-rho)^(1/3)].
///   The paper's series (coefficients of its Jacobi-polynomial expansion, the paper itself was not
///   accessible here; they were read from PyFrac 1.1.1, src/HF_reference_solutions.py, and collected
///   into the polynomial above by our own expansion). Cross-checked in
///   tests/fracture/reference.test.cpp: injected volume 2 pi R^2 int w rho = Q t to 3e-4, the
///   lubrication flux -w^3/mu' dp/dr equals the flux from mass balance to 1e-3, and the pressure that
///   our DDM elasticity gives for this width matches p_net.
/// * K vertex (toughness, inviscid; derived here from Sneddon's penny crack): uniform p_net with
///   K_I = 2 p_net (R/pi)^(1/2) = K_Ic and V = 16 p_net R^3/(3E') = Q t give
///     R = (3 E' Q t / (sqrt(2) pi K'))^(2/5),  p_net = pi K' / (8 sqrt(2 R)),
///     w = (8/pi) p_net R (1 - rho^2)^(1/2) / E'  (w(0) = K' R^(1/2) / (sqrt(2) E')).
/// * Mtilde vertex (leak-off dominated; derived here): injected = leaked, each point leaking
///   2 C' (t - t0)^(1/2) since the front passed it at t0 = t rho^4 (R ~ t^(1/4)):
///     Q t = 4 pi C' R^2 t^(1/2) int_0^1 rho (1 - rho^4)^(1/2) d rho = (pi^2/2) C' R^2 t^(1/2)
///     =>  R = (2 Q / C')^(1/2) t^(1/4) / pi.
/// Units: SI.

#include <cmath>

#include "proppant/core/types.hpp"

namespace proppant::fracture::reference {

/// M vertex: radius [m] at time t [s].
inline double m_vertex_radius(double Ep, double Q, double mup, double t) {
  return 0.6976 * std::pow(Ep * Q * Q * Q * t * t * t * t / mup, 1.0 / 9.0);
}
/// M vertex: time [s] at which the radius is R.
inline double m_vertex_time(double Ep, double Q, double mup, double R) {
  return std::pow(std::pow(R / 0.6976, 9.0) * mup / (Ep * Q * Q * Q), 0.25);
}
/// M vertex: front velocity dR/dt [m/s].
inline double m_vertex_velocity(double Ep, double Q, double mup, double t) {
  return 4.0 / 9.0 * m_vertex_radius(Ep, Q, mup, t) / t;
}
/// M vertex: dimensionless opening Omega(rho), rho = r/R in [0, 1].
inline double m_vertex_shape(double rho) {
  if (rho >= 1.0) return 0.0;
  const double poly =
      1.476181434 + rho * (0.9341340586666667 +
                           rho * (-0.023000026 + rho * (-0.198193824074074 + rho * 0.207147641872428)));
  return std::pow(1.0 - rho, 2.0 / 3.0) * poly +
         0.237267 * (std::sqrt(1.0 - rho * rho) - rho * std::acos(rho));
}
/// M vertex: width [m] at distance r from the source at time t.
inline double m_vertex_width(double Ep, double Q, double mup, double t, double r) {
  const double R = m_vertex_radius(Ep, Q, mup, t);
  return 0.6976 * std::pow(mup * mup * Q * Q * Q * t / (Ep * Ep), 1.0 / 9.0) * m_vertex_shape(r / R);
}
/// M vertex: net pressure [Pa] at distance r > 0 from the source at time t (log-singular at r = 0).
inline double m_vertex_net_pressure(double Ep, double Q, double mup, double t, double r) {
  const double rho = r / m_vertex_radius(Ep, Q, mup, t);
  if (rho >= 1.0 || rho <= 0.0) return 0.0;
  const double tail =
      (2.20161 + rho * (0.0195787 + rho * (0.171565 + rho * 0.103558))) / std::cbrt(1.0 - rho);
  return std::cbrt(Ep * Ep * mup / t) * 0.0931746 * (8.81828 + std::log(1.0 / rho) - tail);
}

/// K vertex: radius [m] at time t [s] (K' the scaled toughness).
inline double k_vertex_radius(double Ep, double Q, double Kp, double t) {
  return std::pow(3.0 * Ep * Q * t / (std::sqrt(2.0) * pi * Kp), 0.4);
}
/// K vertex: time [s] at which the radius is R.
inline double k_vertex_time(double Ep, double Q, double Kp, double R) {
  return std::sqrt(2.0) * pi * Kp * std::pow(R, 2.5) / (3.0 * Ep * Q);
}
/// K vertex: uniform net pressure [Pa].
inline double k_vertex_net_pressure(double Ep, double Q, double Kp, double t) {
  return pi * Kp / (8.0 * std::sqrt(2.0 * k_vertex_radius(Ep, Q, Kp, t)));
}
/// K vertex: width [m] at distance r from the source.
inline double k_vertex_width(double Ep, double Q, double Kp, double t, double r) {
  const double R = k_vertex_radius(Ep, Q, Kp, t);
  if (r >= R) return 0.0;
  return 8.0 / pi * k_vertex_net_pressure(Ep, Q, Kp, t) * R * std::sqrt(1.0 - (r / R) * (r / R)) / Ep;
}
/// K vertex: front velocity [m/s].
inline double k_vertex_velocity(double Ep, double Q, double Kp, double t) {
  return 0.4 * k_vertex_radius(Ep, Q, Kp, t) / t;
}

/// Mtilde vertex: radius [m] at time t [s] (C' = 2 C_L).
inline double mt_vertex_radius(double Q, double Cp, double t) {
  return std::sqrt(2.0 * Q / Cp) * std::pow(t, 0.25) / pi;
}

}  // namespace proppant::fracture::reference
