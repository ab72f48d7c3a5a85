// Proppant transport: an advected step and a smooth bump against the exact translation, and the
// order of accuracy of the donor-cell and limited (MUSCL) schemes measured by halving the cells.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "proppant/fracture/proppant/transport.hpp"
#include "transport_fixture.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {

// A 1 m long row of n cells, 5 mm wide, slurry flux 5e-4 m^2/s (u = 0.1 m/s), no settling, h = 1:
// c is advected unchanged at u. Integrated to t = 4 s (0.4 m). Exact cell averages of the
// translated profile; L1 error sum |c - c_exact| h.
constexpr double length = 1.0, width = 5e-3, flux = 5e-4, speed = flux / width, t_end = 3.83;

// Exact cell average of the profile f on [x1, x2] at time t, profile given by its antiderivative F.
template <class Antiderivative>
double cell_average(Antiderivative F, double x1, double x2, double t) {
  return (F(x2 - speed * t) - F(x1 - speed * t)) / (x2 - x1);
}

// Step (a slab): c0 = 0.3 on [0.0513, 0.3377], 0 elsewhere.
double step_antiderivative(double x) { return 0.3 * std::clamp(x - 0.0513, 0.0, 0.2864); }
// Smooth bump: c0 sin^2(pi (x - a) / l) on [a, a + l], a = 0.1013, l = 0.3, c0 = 0.3.
double bump_antiderivative(double x) {
  constexpr double a = 0.1013, l = 0.3, c0 = 0.3;
  const double y = std::clamp(x - a, 0.0, l);
  return c0 * (0.5 * y - l / (4.0 * pi) * std::sin(2.0 * pi * y / l));
}

template <class Scheme, class Antiderivative>
double l1_error(Index n, Antiderivative F) {
  const TransportGrid grid{n, 1, length / static_cast<double>(n), 1.0};
  ProppantTransport<NoSettling, NoSlip, Scheme> tr(grid);
  VecX m(n);
  for (Index i = 0; i < n; ++i) m[i] = width * cell_average(F, i * grid.hx, (i + 1) * grid.hx, 0.0);
  tr.set_proppant_width(m);
  auto s = proppant::fracture::testing::static_step(
      grid, std::vector<double>(static_cast<std::size_t>(n), width), t_end);
  std::fill(s.qx.begin(), s.qx.end(), flux);
  tr.step(s.input());  // sub-stepped at Courant 1/2
  double e = 0.0;
  for (Index i = 0; i < n; ++i)
    e += std::abs(tr.proppant_width()[i] / width - cell_average(F, i * grid.hx, (i + 1) * grid.hx, t_end)) *
         grid.hx;
  return e;
}

template <class Scheme, class Antiderivative>
double measured_order(const char* label, Antiderivative F) {
  const double e1 = l1_error<Scheme>(200, F), e2 = l1_error<Scheme>(400, F), e3 = l1_error<Scheme>(800, F);
  const double order = std::log2(e2 / e3);
  std::printf("%-28s L1 error n = 200/400/800: %.4e %.4e %.4e  order %.3f (%.3f)\n", label, e1, e2, e3, order,
              std::log2(e1 / e2));
  return order;
}

}  // namespace

// Reference: exact translation c(x, t) = c(x - u t, 0) of the pure advection (5.10) with h = 1,
// no settling, uniform width and flux. Expected orders in L1 (Courant 1/2): first-order upwind
// 1 on smooth data and 1/2 on a discontinuity; limited second-order schemes ~2 on smooth data
// (minmod lower: it clips the smooth extremum) and ~2/3 on a discontinuity (LeVeque, Finite Volume
// Methods for Hyperbolic Problems, 2002, section 8.7). The ranges below bracket those values.
TEST_CASE("An advected step and bump follow the exact translation, the limited scheme's order is measured",
          "[fracture][proppant][transport][order]") {
  CHECK(l1_error<DonorCell>(400, step_antiderivative) < 0.02);  // the front is where it should be
  const double donor_smooth = measured_order<DonorCell>("donor cell, bump", bump_antiderivative);
  const double donor_step = measured_order<DonorCell>("donor cell, step", step_antiderivative);
  const double minmod_smooth = measured_order<Muscl<MinMod>>("MUSCL minmod, bump", bump_antiderivative);
  const double minmod_step = measured_order<Muscl<MinMod>>("MUSCL minmod, step", step_antiderivative);
  const double vanleer_smooth = measured_order<Muscl<VanLeer>>("MUSCL van Leer, bump", bump_antiderivative);
  const double vanleer_step = measured_order<Muscl<VanLeer>>("MUSCL van Leer, step", step_antiderivative);
  CHECK(donor_smooth == Approx(1.0).margin(0.15));
  CHECK(donor_step == Approx(0.5).margin(0.1));
  CHECK(minmod_smooth > 1.6);
  CHECK(vanleer_smooth > 1.9);
  CHECK(minmod_step > 0.6);
  CHECK(vanleer_step > 0.6);
  // The limited scheme is more accurate than upwind at equal cells.
  CHECK(l1_error<Muscl<VanLeer>>(400, step_antiderivative) <
        0.5 * l1_error<DonorCell>(400, step_antiderivative));
}
