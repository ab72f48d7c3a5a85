// The power-law slot of Figures 3.5 and 3.14 without particles: with the slot's low-shear
// cut-off (Slot::power_law_min_shear_rate, 1e-3 u_max / B) the flow engine reaches the
// power-law profile (3.1), whose centre velocity is (3.10)'s u_max; the former cut-off u_max / B
// (a Newtonian core over 70 % of the width at n 0.2) gives 1.125 u_max (a 1-D steady solve of the
// cut-off slot at the same flux: 1.1247; with 1e-3 u_max / B: 1.00005) and fails the same check.
// And the lubrication film's viscosity (no longer the zero-shear one) that made the small
// cut-off usable.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/cfd/incompressible_flow.hpp"
#include "proppant/geometry/slot.hpp"
#include "proppant/rheology/newtonian.hpp"
#include "proppant/rheology/power_law.hpp"
#include "proppant/solver/detail/lubrication_pairs.hpp"

using namespace proppant;
using namespace proppant::geometry;

namespace {
struct Centre {
  double u_over_umax = 0.0;  // centre velocity / (3.10)'s u_max
  double change = 0.0;       // relative change of the centre velocity over the last fifth of the run
  long steps = 0;
};

// The particle-free slot started from the profile (3.1) as the example starts it, held at U by
// the flow-rate controller, adaptive (Courant 0.5) steps to t_end [s].
Centre centre_velocity(const Slot& slot, double min_shear_rate, double t_end) {
  rheology::PowerLaw::Params pl;
  pl.consistency = slot.params().consistency;
  pl.flow_index = slot.params().flow_index;
  pl.min_shear_rate = min_shear_rate;
  cfd::FlowParams fp;
  fp.density = slot.params().fluid_density;
  fp.max_time_step = 1e-3;
  cfd::IncompressibleFlow flow(slot.grid(), slot.boundary(), rheology::PowerLaw(pl), fp);
  flow.set_drive(slot.drive());
  const double y0 = slot.params().origin.y();
  flow.set_velocity([&](const Vec3& x) { return Vec3(slot.profile(x.y() - y0), 0.0, 0.0); });
  const auto n = slot.grid().cells();
  auto centre = [&] {  // an even number of cells across: the mean of the two middle rows
    const auto& u = flow.velocity(0);
    return 0.5 * (u(n[0] / 2, n[1] / 2 - 1, n[2] / 2) + u(n[0] / 2, n[1] / 2, n[2] / 2));
  };
  Centre c;
  double at80 = 0.0;
  while (flow.time() < t_end) {
    flow.step();
    ++c.steps;
    if (at80 == 0.0 && flow.time() >= 0.8 * t_end) at80 = centre();
  }
  c.u_over_umax = centre() / slot.max_velocity();
  c.change = std::abs(centre() / at80 - 1.0);
  return c;
}
}  // namespace

TEST_CASE("A power-law slot (n 0.2, Re_s 1000) reaches (3.10)'s centre velocity with the slot's cut-off",
          "[geometry][slot][cfd][power_law]") {
  // The study's fluid (K 0.1 Pa s^n, n 0.2, Re_s 1000 by (6.9)), d/W 0.25 at 8 cells per d: 32
  // cells across; a short slot (1d x W x 1d: the flow is x- and z-invariant). From a plug the
  // wall layer (nu ~ 2.3e-7 m^2/s, B^2 / nu ~ 3 s) takes seconds: started from (3.1), 0.1 s
  // (~1000 steps) shows whether (3.1) is the steady state. With the u_max / B cut-off the centre
  // leaves it within that time (from a plug it passes 1.118 u_max at 0.3 s, towards 1.125).
  SlotParams p;
  p.flow_index = 0.2;
  p.consistency = 0.1;
  p.diameter_over_width = 0.25;
  p.length_diameters = 1.0;
  p.height_diameters = 1.0;
  p.concentration = 0.0;
  const Slot s(p);
  const double t_end = 0.1;
  const Centre now = centre_velocity(s, s.power_law_min_shear_rate(), t_end);
  const Centre old = centre_velocity(s, s.max_velocity() / (0.5 * s.width()), t_end);
  INFO("slot cut-off: u_c / u_max = " << now.u_over_umax << " (change over the last 20 % " << now.change
                                      << ", " << now.steps << " steps); u_max / B cut-off: "
                                      << old.u_over_umax << " (change " << old.change << ")");
  CHECK(now.change < 2e-3);  // steady
  // 1 %: the discretisation of the steep wall layer (the power-law shear rate rises as (y'/B)^5
  // to 6 u_max / B at the wall) on 32 cells: measured 2026-12-15 0.9972 u_max (-0.28 %), changing
  // by 2e-4 over the last 20 %, the old cut-off 1.102 and rising (docs/validation.md); the
  // cut-off itself moves the steady centre velocity by 5e-5 (the 1-D solve).
  CHECK(std::abs(now.u_over_umax - 1.0) < 0.01);
  CHECK(old.u_over_umax > 1.05);  // the defect the check exists for
}

TEST_CASE("The lubrication film takes the power-law viscosity at |v_rel| / gap, bounded by the cut-off",
          "[geometry][slot][solver][power_law]") {
  rheology::PowerLaw::Params pl;
  pl.consistency = 0.1;
  pl.flow_index = 0.2;
  pl.min_shear_rate = 0.5;
  const rheology::PowerLaw fluid(pl);
  const double a = 2e-4, fraction = 1e-3;
  // Sliding at 0.1 m/s over a 1e-5 m gap: 1e4 1/s, K 1e4^(-0.8).
  CHECK_THAT(solver::detail::film_viscosity(fluid, Vec3(0.1, 0.0, 0.0), 1e-5, a, fraction),
             Catch::Matchers::WithinRel(0.1 * std::pow(1e4, -0.8), 1e-12));
  // The gap floored at min_gap_fraction a (2e-7 m) as in the correction: 0.1 m/s / 2e-7 m.
  CHECK_THAT(solver::detail::film_viscosity(fluid, Vec3(0.0, 0.06, 0.08), 1e-9, a, fraction),
             Catch::Matchers::WithinRel(0.1 * std::pow(0.1 / 2e-7, -0.8), 1e-12));
  // At rest: the fluid's cut-off, K gamma_min^(n-1), the former (zero-shear) value.
  CHECK_THAT(solver::detail::film_viscosity(fluid, Vec3::Zero(), 1e-5, a, fraction),
             Catch::Matchers::WithinRel(fluid.viscosity(0.0), 1e-14));
  // Newtonian: mu whatever the motion.
  CHECK(solver::detail::film_viscosity(rheology::Newtonian({1e-3}), Vec3(1.0, 0.0, 0.0), 1e-6, a, fraction) ==
        1e-3);
}
