// The hydraulic simulator and the proppant transport stepped together (proppant_coupling.hpp):
// a growing radial fracture (PyFrac's radial M set-up, re-meshed three times on the way) fed a
// slurry; proppant volume conserved to rounding across steps and re-meshings, 0 <= c <= c_max,
// no proppant outside the fracture, the pack width a lower bound of the width.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/fracture/initial_state.hpp"
#include "proppant/fracture/proppant/transport_models.hpp"
#include "proppant/fracture/proppant_coupling.hpp"

using namespace proppant;
using namespace proppant::fracture;

TEST_CASE("Coupled fracture and proppant: proppant conserved to rounding through steps and re-meshings",
          "[fracture][proppant][coupling]") {
  Solid solid;
  solid.youngs_modulus = 3.3e10;
  solid.poisson_ratio = 0.4;
  solid.toughness = 0.5;
  solid.leak_off_coefficient = 1e-5;
  Fluid fluid;
  fluid.consistency = 1.1e-3;
  Injection inj;
  inj.rates = {1e-3};
  SimulationControls ctl;
  ctl.step.front = FrontAdvance::explicit_front;
  ctl.step.asymptote = TipAsymptote::universal;
  const Mesh mesh = Mesh::centred(41, 41, 0.3, 0.3);
  PlanarFracture sim(solid, fluid, inj, ctl,
                     radial_start(mesh, solid, fluid, inj, RadialVertex::viscosity, 0.1));
  TransportParams tp;
  tp.particle.particle_diameter = 1e-5;  // the widths here are ~0.1 mm: a fine particle passes
  LiuSlipTransport<> transport(transport_grid(mesh), tp);
  ProppantFracture coupled(sim, transport, [](double, double) { return 0.1; });
  double worst = 0, cmax_seen = 0;
  bool outside = false, below_pack = false;
  coupled.advance_to(2.0, [&](const auto& c) {
    worst = std::max(worst, std::abs(c.proppant_balance_error()));
    const FractureState& s = c.fracture().state();
    const VecX& m = c.transport().proppant_width();
    for (Index k = 0; k < m.size(); ++k) {
      if (s.w[k] > 0) cmax_seen = std::max(cmax_seen, m[k] / s.w[k]);
      if (s.w[k] <= 0 && m[k] > 0) outside = true;
      if (m[k] / tp.max_concentration > s.w[k] * (1 + 1e-9)) below_pack = true;
    }
  });
  const ProppantTally& t = coupled.tally();
  WARN("coupled radial run to 2 s: " << sim.state().remeshings << " re-meshings, proppant admitted "
                                     << t.admitted << " m^3, stored " << transport.stored_volume()
                                     << " m^3, re-meshing change " << t.remesh_change
                                     << " m^3, worst balance " << worst << ", max c " << cmax_seen);
  CHECK(sim.state().remeshings >= 3);
  CHECK(t.admitted > 0.5 * t.offered);
  CHECK(worst < 1e-10);
  CHECK(std::abs(t.remesh_change) < 1e-3 * t.admitted);
  CHECK(cmax_seen <= tp.max_concentration * (1 + 1e-12));
  CHECK_FALSE(outside);
  CHECK_FALSE(below_pack);
}
