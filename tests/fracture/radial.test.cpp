// Build step 3 of docs/fracture.md: radial fractures in the viscosity (M) and toughness (K)
// vertices with PyFrac 1.1.1's benchmark set-up (benchmarks/simulparam_and_tolerances.py:
// 41 x 41 cells on +-0.3 m, nu 0.4, E 3.3e10 Pa, Q0 1e-3 m^3/s; M: mu 1.1e-3 Pa s, K_Ic 0.5,
// start R = 0.1 m; K: mu 0, K_Ic 1e6, start R = 0.15 m; re-meshing by domain doubling).
// Tolerances are PyFrac's own benchmark tolerances: mean front radius 5 %, centre width 5 % (M) and
// 8 % (K, PyFrac: 0.079-0.081). The tests stop at t = 200 s (7 re-meshings); the full runs to 1e5 s
// are examples/10_planar_fracture (docs/validation.md).
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/fracture/benchmarks.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {
struct Checked {
  double radius_error = 0, width_error = 0, worst_mass = 0;
  int remeshings = 0, steps = 0;
};

// Run to each output time; record the worst mass-balance error over every accepted step.
std::vector<Checked> run(bool toughness, FrontAdvance front, TipAsymptote tip,
                         const std::vector<double>& outputs) {
  benchmarks::Setup c = toughness ? benchmarks::radial_toughness() : benchmarks::radial_viscosity();
  c.controls.step.front = front;
  c.controls.step.asymptote = tip;
  PlanarFracture sim(c.solid, c.fluid, c.injection, c.controls, c.start(benchmarks::radial_mesh()));
  const double Ep = c.solid.plane_strain_modulus(), Q = 1e-3, mup = c.fluid.scaled_consistency(),
               Kp = c.solid.scaled_toughness();
  std::vector<Checked> out;
  double worst = 0;
  for (double t : outputs) {
    sim.advance_to(t, [&](const PlanarFracture& f) {
      worst = std::max(worst, std::abs(f.state().mass_balance_error()));
    });
    const FractureState& s = sim.state();
    const double R = mean_front_radius(s, 0, 0);
    const double Ra = toughness ? reference::k_vertex_radius(Ep, Q, Kp, s.time)
                                : reference::m_vertex_radius(Ep, Q, mup, s.time);
    const double w0 = s.w[s.mesh.locate(0, 0)];
    const double wa = toughness ? reference::k_vertex_width(Ep, Q, Kp, s.time, 0)
                                : reference::m_vertex_width(Ep, Q, mup, s.time, 0);
    out.push_back({R / Ra - 1, w0 / wa - 1, worst, s.remeshings, sim.statistics().steps});
  }
  return out;
}
}  // namespace

TEST_CASE(
    "Radial M vertex, explicit front with the M asymptote (PyFrac's benchmark): radius and centre width "
    "within 5 %",
    "[fracture][radial][verification]") {
  const auto r = run(false, FrontAdvance::explicit_front, TipAsymptote::viscosity, {2.0, 200.0});
  for (std::size_t k = 0; k < r.size(); ++k) {
    WARN("radial M explicit, output " << k << ": radius error " << r[k].radius_error << ", w0 error "
                                      << r[k].width_error << ", steps " << r[k].steps << ", re-meshings "
                                      << r[k].remeshings << ", worst mass error " << r[k].worst_mass);
    CHECK(std::abs(r[k].radius_error) < 0.05);
    CHECK(std::abs(r[k].width_error) < 0.05);
    CHECK(r[k].worst_mass < 1e-10);
  }
  CHECK(r.back().remeshings >= 6);  // 0.3 m -> 17.9 m radius needs 7 doublings of the +-0.3 m domain
}

TEST_CASE("Radial M vertex, implicit front with the universal asymptote (our default): within 5 %",
          "[fracture][radial][verification]") {
  const auto r = run(false, FrontAdvance::implicit_front, TipAsymptote::universal, {2.0});
  WARN("radial M implicit U1 at t = 2 s: radius error " << r[0].radius_error << ", w0 error "
                                                        << r[0].width_error);
  CHECK(std::abs(r[0].radius_error) < 0.05);
  CHECK(std::abs(r[0].width_error) < 0.05);
  CHECK(r[0].worst_mass < 1e-10);
}

TEST_CASE(
    "Radial K vertex (inviscid, volume control), explicit front: radius within 5 %, centre width within 8 %",
    "[fracture][radial][verification]") {
  const auto r = run(true, FrontAdvance::explicit_front, TipAsymptote::toughness, {2.0, 200.0});
  for (std::size_t k = 0; k < r.size(); ++k) {
    WARN("radial K explicit, output " << k << ": radius error " << r[k].radius_error << ", w0 error "
                                      << r[k].width_error << ", worst mass error " << r[k].worst_mass);
    CHECK(std::abs(r[k].radius_error) < 0.05);
    CHECK(std::abs(r[k].width_error) < 0.08);
    CHECK(r[k].worst_mass < 1e-10);
  }
}

// The dissertation's front ((5.5)-(5.6), FrontAdvance::dissertation) in the toughness regime,
// where its fixed point K_I = K_Ic is the regime's asymptote: same benchmark, to t = 0.01 s (one
// re-meshing); PyFrac's K tolerances. Example 10 (`--front dissertation`) gives -0.72 % / +1.37 %
// at t = 2 s. The criterion is undefined for K_Ic = 0: refused at construction.
TEST_CASE("Radial K vertex, dissertation front (5.5)-(5.6): radius within 5 %, centre width within 8 %",
          "[fracture][radial][dissertation]") {
  const auto r = run(true, FrontAdvance::dissertation, TipAsymptote::toughness, {0.01});
  WARN("radial K dissertation front at t = 0.01 s: radius error "
       << r[0].radius_error << ", w0 error " << r[0].width_error << ", " << r[0].steps << " steps, "
       << r[0].remeshings << " re-meshings, worst mass error " << r[0].worst_mass);
  CHECK(std::abs(r[0].radius_error) < 0.05);
  CHECK(std::abs(r[0].width_error) < 0.08);
  CHECK(r[0].worst_mass < 1e-10);
  const benchmarks::Setup k = benchmarks::radial_toughness();
  benchmarks::Setup c = k;
  c.solid.toughness = 0.0;
  c.controls.step.front = FrontAdvance::dissertation;
  CHECK_THROWS_AS(
      PlanarFracture(c.solid, c.fluid, c.injection, c.controls, k.start(benchmarks::radial_mesh())),
      InvalidParameter);
}
