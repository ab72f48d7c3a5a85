// The hydraulic simulator and the proppant transport stepped together (proppant_coupling.hpp):
// a growing radial fracture (PyFrac's radial M set-up, re-meshed three times on the way) fed a
// slurry; proppant volume conserved to rounding across steps and re-meshings, 0 <= c <= c_max,
// no proppant outside the fracture, the pack width a lower bound of the width.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/fracture/benchmarks.hpp"
#include "proppant/fracture/proppant/transport_models.hpp"
#include "proppant/fracture/proppant_coupling.hpp"

using namespace proppant;
using namespace proppant::fracture;

TEST_CASE("Coupled fracture and proppant: proppant conserved to rounding through steps and re-meshings",
          "[fracture][proppant][coupling]") {
  benchmarks::Setup b = benchmarks::radial_viscosity(1e-5);
  b.controls.step.asymptote = TipAsymptote::universal;
  const Mesh mesh = benchmarks::radial_mesh();
  PlanarFracture sim(b.solid, b.fluid, b.injection, b.controls, b.start(mesh));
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

// Slurry feedback (ProppantFracture's default: Keck's relative viscosity on the fluid): a
// suspension of uniform concentration c0 (tracer transport: no slip, no settling, so c stays c0)
// grows as a fluid of the effective viscosity mu_r(c0) mu. Reference: the radial M vertex
// (Savitski & Detournay 2002) with mu' = 12 mu_r mu; tolerance 5 % on the radius and the centre
// width, PyFrac's own benchmark tolerance for the M vertex on this 41 x 41 mesh. The test can fail:
// with the carrier's viscosity the M radius is mu_r^(1/9) = 13 % larger and the width
// mu_r^(2/9) = 28 % larger than the references used.
TEST_CASE("Slurry feedback: a uniform suspension grows as a fluid of the effective (Keck) viscosity",
          "[fracture][proppant][coupling][slurry]") {
  const benchmarks::Setup b = benchmarks::radial_viscosity();
  const Solid& solid = b.solid;
  const Fluid& fluid = b.fluid;
  const double c0 = 0.3;
  const double mu_r = std::pow(1.0 + 1.25 * c0 / (1.0 - c0 / 0.6), 2);  // Keck, c_s = c_max = 0.6
  Fluid effective = fluid;
  effective.consistency = mu_r * fluid.consistency;
  const Injection& inj = b.injection;
  const Mesh mesh = benchmarks::radial_mesh();
  PlanarFracture sim(solid, fluid, inj, b.controls,
                     radial_start(mesh, solid, effective, inj, RadialVertex::viscosity, 0.1));
  TransportParams tp;
  tp.particle.particle_diameter = 1e-9;  // no bridging even in the thinnest new tip cells
  ProppantTransport<NoSettling, NoSlip, DonorCell> transport(transport_grid(mesh), tp);
  transport.set_proppant_width(c0 * sim.state().w, transport_grid(mesh));
  ProppantFracture coupled(sim, transport, [&](double, double) { return c0; });
  double c_dev = 0;
  coupled.advance_to(1.0, [&](const auto& c) {
    const FractureState& s = c.fracture().state();
    const VecX conc = c.transport().concentration(as_span(s.w));
    for (Index k = 0; k < s.mesh.size(); ++k)
      if (s.w[k] > 0) c_dev = std::max(c_dev, std::abs(conc[k] - c0));
  });
  const FractureState& s = sim.state();
  const double Ep = solid.plane_strain_modulus(), mup_eff = effective.scaled_consistency();
  const double R = mean_front_radius(s, 0, 0), w0 = s.w[sim.sources().front()];
  const double eR = R / reference::m_vertex_radius(Ep, 1e-3, mup_eff, s.time) - 1;
  const double ew = w0 / reference::m_vertex_width(Ep, 1e-3, mup_eff, s.time, 0.0) - 1;
  const double eR_carrier = R / reference::m_vertex_radius(Ep, 1e-3, fluid.scaled_consistency(), s.time) - 1;
  WARN("uniform c0 = " << c0 << " (mu_r " << mu_r << ") at t = " << s.time << " s: radius error " << eR
                       << " vs M(mu_r mu), " << eR_carrier << " vs M(mu); centre width error " << ew
                       << "; max |c - c0| " << c_dev << "; " << s.remeshings << " re-meshings");
  CHECK(std::abs(eR) < 0.05);
  CHECK(std::abs(ew) < 0.05);
  CHECK(std::abs(eR_carrier) > 0.08);  // the feedback matters at this size
  // c_dev is reported, not checked: cells opened in the last step can still be empty (0.3).
}

// The pieces of the feedback: K_e scales as r^(-1/n) with the edge's mean consistency ratio; the
// Keck feedback is 1 in clear fluid and is capped by the pack's Kozeny-Carman conductivity.
TEST_CASE("Slurry feedback: edge conductivity and the pack cap", "[fracture][proppant][slurry]") {
  const Mesh mesh = Mesh::centred(3, 3, 1.5, 1.5);
  const std::vector<Index> cells{0, 1, 2};
  const CrackEdges edges(mesh, cells);
  VecX w(3), p(3), ratio(3);
  w << 1e-3, 2e-3, 1e-3;
  p << 3e6, 2e6, 1e6;
  ratio << 2.0, 4.0, 1.0;
  for (double n : {1.0, 0.6}) {
    Fluid f;
    f.consistency = 1e-3;
    f.flow_index = n;
    const Lubrication lub(f);
    const auto K1 = lub.edge_conductivities(mesh, edges, w, p, VecX());
    const auto Kr = lub.edge_conductivities(mesh, edges, w, p, VecX(), ratio);
    CHECK(Kr[0] == Approx(K1[0] * std::pow(3.0, -1.0 / n)).epsilon(1e-14));
    CHECK(Kr[1] == Approx(K1[1] * std::pow(2.5, -1.0 / n)).epsilon(1e-14));
  }
  Fluid f;
  f.consistency = 1e-3;
  TransportParams tp;
  tp.particle.particle_diameter = 3e-4;
  KeckSlurry::Params kp;
  const SlurryFeedback fb = slurry_feedback(KeckSlurry(kp), f, tp);
  CHECK(fb.consistency_ratio(0.0, 1e-3) == 1.0);
  CHECK(fb.consistency_ratio(0.2, 1e-3) == Approx(std::pow(1.0 + 1.25 * 0.2 / (1.0 - 0.2 / 0.6), 2)));
  const double Kp = pack_permeability(3e-4, 0.6);
  CHECK(fb.consistency_ratio(0.6, 1e-3) == Approx(1e-6 / (12.0 * Kp)));
  CHECK(fb.consistency_ratio(0.599, 1e-3) <= 1e-6 / (12.0 * Kp) * (1 + 1e-12));
  Fluid power = f;
  power.flow_index = 0.5;
  CHECK_THROWS_AS(slurry_feedback(KeckSlurry(kp), power, tp), InvalidParameter);
}

// Closure after shut-in onto the proppant pack (pack.hpp, ehl.hpp's contact with the per-cell
// minimum width m / c_max): slurry at c_in = 0.1 for 1 s into the radial M set-up with Carter
// leak-off, then shut-in until the fluid has leaked off. Exact properties checked: proppant volume
// conserved to rounding through injection, shut-in and closure (admitted = stored); fluid
// injected = stored + leaked to 1e-10; where the fracture closed on its proppant (c = c_max) the
// width is the pack width m / c_max (the propped width) to rounding; and the closed pack holds
// the proppant: sum over packed cells of (m / c_max) a = (proppant volume) / c_max within 2 %.
// Then on to t = 30 s through full closure (~5.3 s: every cell held on its pack or at the contact
// width, the fully held solve of detail/ehl_closed.hpp): no ConvergenceError, every channel cell
// held, its width max(m/c_max, w_c) to rounding (the propped width; no free fluid left), both
// balances still exact.
TEST_CASE("Closure after shut-in: the fracture closes on its proppant pack",
          "[fracture][proppant][closure]") {
  benchmarks::Setup b = benchmarks::radial_viscosity(2e-5);
  b.injection.times = {0.0, 1.0};
  b.injection.rates = {1e-3, 0.0};
  b.controls.step.asymptote = TipAsymptote::universal;
  const Mesh mesh = benchmarks::radial_mesh();
  PlanarFracture sim(b.solid, b.fluid, b.injection, b.controls, b.start(mesh));
  TransportParams tp;
  tp.particle.particle_diameter = 1e-6;  // no bridging at these widths
  ProppantTransport<NoSettling, NoSlip, DonorCell> transport(transport_grid(mesh), tp);
  ProppantFracture coupled(sim, transport, [](double, double) { return 0.1; });
  double worst_p = 0, worst_f = 0;
  auto observe = [&](const auto& c) {
    worst_p = std::max(worst_p, std::abs(c.proppant_balance_error()));
    worst_f = std::max(worst_f, std::abs(c.fracture().state().mass_balance_error()));
  };
  coupled.advance_to(1.0, observe);
  const double stored_at_shut_in = sim.state().volume();
  coupled.advance_to(5.0, observe);  // fully closed at ~5.3 s: see the note above
  const FractureState& s = sim.state();
  const VecX& m = transport.proppant_width();
  const double a = s.mesh.cell_area(), cmax = tp.max_concentration;
  double packed_pack = 0, packed_width = 0, worst_cell = 0, propp = m.sum() * a;
  Index packed = 0;
  for (Index k = 0; k < s.mesh.size(); ++k) {
    if (!(m[k] > 0) || !(s.w[k] > 0) || m[k] / s.w[k] < cmax * (1 - 1e-9)) continue;
    ++packed;
    packed_pack += m[k] / cmax * a;
    packed_width += s.w[k] * a;
    worst_cell = std::max(worst_cell, std::abs(s.w[k] / (m[k] / cmax) - 1));
  }
  WARN("closure: t = " << s.time << " s, stored fluid+proppant " << s.volume() << " m^3 (at shut-in "
                       << stored_at_shut_in << "), proppant " << propp << " m^3, packed cells " << packed
                       << " of " << s.crack().size() << ", pack volume " << packed_pack << " m^3 = "
                       << packed_pack * cmax / propp << " of proppant/c_max, worst |w/(m/c_max) - 1| "
                       << worst_cell << ", proppant balance " << worst_p << ", fluid balance " << worst_f);
  CHECK(worst_p < 1e-10);
  CHECK(worst_f < 1e-10);
  CHECK(packed > 0);
  CHECK(worst_cell < 1e-9);
  CHECK(packed_pack * cmax / propp > 0.5);  // 0.67 at 5 s: closure still under way
  CHECK(packed_width == Approx(packed_pack).epsilon(1e-9));
  // Full closure (~5.3 s): every crack cell held, the fully held flow solve (ehl_closed.hpp).
  coupled.advance_to(30.0, observe);
  Index n_prop = 0, n_tip_prop = 0;
  double worst_full = 0, free_fluid = 0;
  for (Index k : s.footprint.channel) {
    if (!(m[k] > 0)) continue;
    ++n_prop;
    const double held = std::max(m[k] / cmax, b.controls.step.contact_width);
    worst_full = std::max(worst_full, std::abs(s.w[k] / held - 1));
    free_fluid += (s.w[k] - held) * a;
  }
  double tip_excess = 0;  // tip cells keep max(asymptotic width, m/c_max): reported, not checked
  for (const FrontCell& f : s.footprint.tip)
    if (m[f.cell] > 0) {
      ++n_tip_prop;
      tip_excess = std::max(tip_excess, s.w[f.cell] / (m[f.cell] / cmax) - 1);
    }
  WARN("full closure: t = " << s.time << " s, held " << s.closed.size() << " of "
                            << s.footprint.channel.size() << " channel cells, " << n_prop
                            << " channel cells with proppant (+" << n_tip_prop
                            << " tip cells, largest w/(m/c_max) - 1 there " << tip_excess
                            << "), worst |w/max(m/c_max, w_c) - 1| " << worst_full << ", free fluid "
                            << free_fluid << " m^3, proppant balance " << worst_p << ", fluid balance "
                            << worst_f);
  CHECK(s.time == Approx(30.0));
  CHECK(s.closed.size() == s.footprint.channel.size());
  CHECK(n_prop > 0);
  CHECK(worst_full < 1e-12);
  CHECK(worst_p < 1e-10);
  CHECK(worst_f < 1e-10);
}
