#pragma once
/// \file
/// PKN reference (Perkins & Kern 1961; Nordgren 1972): a fracture of fixed height h, long compared
/// with h, each vertical section a plane-strain crack under uniform net pressure p:
/// w(x, z) = w0(x) (1 - (2z/h)^2)^(1/2), p = E' w0 / (2h), section area pi h w0 / 4, section flux
/// q = -(pi h w0^3 / (64 mu)) dp/dx. Mass balance gives Nordgren's equation
///   dw0/dt = D d^2(w0^4)/dx^2,   D = E' / (128 mu h),
/// with the wing's injection q(0) = Q_w and w0(L) = 0. It is self-similar, w0 = W0 t^(1/5) psi(xi),
/// xi = x / L, L = L0 t^(4/5); with F = psi^4 normalised so that D W0^3 / L0^2 = 1:
///   F'' = (psi - 4 xi psi') / 5,   psi ~ (3/5)^(1/3) (1 - xi)^(1/3) at the tip,
/// integrated here from the tip to xi = 0 (RK4, 40000 steps after a 1e-6 start), and the flux
/// condition fixes W0 and L0:
///   L(t) = a (E' Q_w^3 t^4 / (mu h^4))^(1/5),   w0(0, t) = b (mu Q_w^2 t / (E' h))^(1/5),
///   a = 128^(-4/5) (512 / (pi |F'(0)|))^(3/5),  b = 128^(-1/5) (512 / (pi |F'(0)|))^(2/5) F(0)^(1/4)
/// (computed: a = 0.5786, b = 2.922; Nordgren's rounded 0.68 (G/(1-nu))^(1/5) form gives 0.592, 2.3 %
/// higher; PyFrac 1.1.1's PKN_solution, with its total rate Q0 = 2 Q_w, agrees to 0.1 %; checked in
/// tests/fracture/reference.test.cpp). Q_w is the rate into one wing (half the well's rate).
/// Units: SI.

#include <cmath>

#include "proppant/core/types.hpp"

namespace proppant::fracture::reference {

/// The two numbers of Nordgren's similarity solution, F(0) and F'(0).
struct NordgrenProfile {
  double F0, dF0;
};

inline NordgrenProfile nordgren_profile() {
  static const NordgrenProfile p = [] {
    const double c = std::cbrt(0.6), eps = 1e-6;
    // y = (F, F') as functions of xi, from xi = 1 - eps to 0.
    double F = std::pow(c, 4) * std::pow(eps, 4.0 / 3.0), dF = -(4.0 / 3.0) * std::pow(c, 4) * std::cbrt(eps);
    auto rhs = [](double x, double f, double df, double& d1, double& d2) {
      const double fp = std::max(f, 1e-300);
      const double psi = std::pow(fp, 0.25), dpsi = df / (4.0 * std::pow(fp, 0.75));
      d1 = df;
      d2 = (psi - 4.0 * x * dpsi) / 5.0;
    };
    const int n = 40000;
    // Steps graded towards the tip (x = 1 - eps (1/eps)^(s)) resolve the (1 - xi)^(1/3) behaviour.
    double x = 1.0 - eps;
    for (int k = 1; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      const double xn = k == n ? 0.0 : 1.0 - std::pow(eps, 1.0 - s);
      const double h = xn - x;
      double k1a, k1b, k2a, k2b, k3a, k3b, k4a, k4b;
      rhs(x, F, dF, k1a, k1b);
      rhs(x + 0.5 * h, F + 0.5 * h * k1a, dF + 0.5 * h * k1b, k2a, k2b);
      rhs(x + 0.5 * h, F + 0.5 * h * k2a, dF + 0.5 * h * k2b, k3a, k3b);
      rhs(x + h, F + h * k3a, dF + h * k3b, k4a, k4b);
      F += h / 6.0 * (k1a + 2 * k2a + 2 * k3a + k4a);
      dF += h / 6.0 * (k1b + 2 * k2b + 2 * k3b + k4b);
      x = xn;
    }
    return NordgrenProfile{F, dF};
  }();
  return p;
}

/// a of L = a (E' Q_w^3 t^4 / (mu h^4))^(1/5).
inline double pkn_length_coefficient() {
  const NordgrenProfile p = nordgren_profile();
  return std::pow(128.0, -0.8) * std::pow(512.0 / (pi * std::abs(p.dF0)), 0.6);
}
/// b of w0(0) = b (mu Q_w^2 t / (E' h))^(1/5).
inline double pkn_width_coefficient() {
  const NordgrenProfile p = nordgren_profile();
  return std::pow(128.0, -0.2) * std::pow(512.0 / (pi * std::abs(p.dF0)), 0.4) * std::pow(p.F0, 0.25);
}
/// PKN half-length [m] of each wing at time t (Q_w: rate into one wing, mu the viscosity).
inline double pkn_length(double Ep, double Qw, double mu, double h, double t) {
  return pkn_length_coefficient() * std::pow(Ep * Qw * Qw * Qw * std::pow(t, 4) / (mu * std::pow(h, 4)), 0.2);
}
/// PKN maximum width [m] at the well at time t.
inline double pkn_width(double Ep, double Qw, double mu, double h, double t) {
  return pkn_width_coefficient() * std::pow(mu * Qw * Qw * t / (Ep * h), 0.2);
}

}  // namespace proppant::fracture::reference
