// The reference solutions themselves, against independent closed forms.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/fracture/reference/pkn.hpp"
#include "proppant/fracture/reference/radial.hpp"

using namespace proppant;
using namespace proppant::fracture;

TEST_CASE("PKN (Nordgren) similarity constants against PyFrac 1.1.1's PKN_solution closed form",
          "[fracture][reference]") {
  // PyFrac (src/HF_reference_solutions.py: PKN_solution), with the well's total rate Q0 = 2 Q_w:
  //   L = 1.001 (Q0^3 E' t^4 / (4 pi^3 mu h^4))^(1/5)
  //   section-mean width at the well = 1.326 (pi^3 mu Q0^2 t / (8 E' h))^(1/5) = (pi/4) w0.
  // Its constants are printed to 4 digits (1.326: +-0.04 %), so 0.2 % is the comparison's
  // resolution; the two are computed independently (ours integrates Nordgren's ODE).
  const double Ep = 3.93e10, Qw = 5e-4, mu = 1.1e-3, h = 6.0;
  for (double t : {10.0, 1000.0, 1e5}) {
    const double Q0 = 2 * Qw;
    const double L_pf =
        1.001 * std::pow(Q0 * Q0 * Q0 * Ep * std::pow(t, 4) / (4 * pi * pi * pi * mu * std::pow(h, 4)), 0.2);
    const double wmean_pf = 1.326 * std::pow(pi * pi * pi * mu * Q0 * Q0 * t / (Ep * h * 8), 0.2);
    CHECK(reference::pkn_length(Ep, Qw, mu, h, t) / L_pf - 1 == Approx(0).margin(2e-3));
    CHECK((pi / 4) * reference::pkn_width(Ep, Qw, mu, h, t) / wmean_pf - 1 == Approx(0).margin(2e-3));
  }
  // The similarity profile's tip behaviour psi ~ (3/5)^(1/3) (1 - xi)^(1/3) is the start of the
  // integration; F(0) and F'(0) must be positive / negative and finite.
  const auto p = reference::nordgren_profile();
  CHECK(p.F0 > 0);
  CHECK(p.dF0 < 0);
}

TEST_CASE("M~ radius: Carter's volume balance of a radial fracture growing as t^(1/4)",
          "[fracture][reference]") {
  // All injected fluid leaked: Q t = int_0^R 2 pi r 2 C' sqrt(t - t0(r)) dr with t0 = t (r/R)^4
  // gives Q t = pi^2 (C'/2) sqrt(t) R^2. Check by quadrature of that integral.
  const double Q = 0.01, Cp = 1e-4, t = 1000.0;
  const double R = reference::mt_vertex_radius(Q, Cp, t);
  const int n = 200000;
  double leaked = 0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * R / n;
    leaked += 2 * pi * r * 2 * Cp * std::sqrt(t - t * std::pow(r / R, 4)) * (R / n);
  }
  CHECK(leaked / (Q * t) == Approx(1).epsilon(1e-6));
}
