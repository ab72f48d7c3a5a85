// Growth verification beyond the radial vertices (docs/validation.md, fracture rows):
//  * mesh convergence of the radial M benchmark (PyFrac's set-up, explicit front, M tip) at
//    t = 200 s on 21, 31 and 41 cells per side: the radius error must fall at least as the first
//    order ILSA is known for (Peirce & Detournay 2008 report first order; measured here ~2);
//  * leak-off dominated radial growth against Carter's volume balance (the M~ radius law);
//  * fluid mass conservation with leak-off: injected = stored + leaked after every step.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/fracture/benchmarks.hpp"

using namespace proppant;
using namespace proppant::fracture;

TEST_CASE("Radial M benchmark: the radius error converges with the mesh (21, 31, 41 cells per side)",
          "[fracture][radial][convergence]") {
  const benchmarks::Setup b = benchmarks::radial_viscosity();
  std::vector<double> err;
  const std::vector<int> ns{21, 31, 41};
  for (int n : ns) {
    PlanarFracture sim(b.solid, b.fluid, b.injection, b.controls, b.start(benchmarks::radial_mesh(n)));
    sim.advance_to(2.0);  // the output times of example 10 (the landing changes the steps)
    sim.advance_to(200.0);
    const double R = mean_front_radius(sim.state(), 0, 0);
    err.push_back(std::abs(R / reference::m_vertex_radius(b.solid.plane_strain_modulus(), 1e-3,
                                                          b.fluid.scaled_consistency(), 200.0) -
                           1));
  }
  const double order = std::log(err[0] / err[2]) / std::log(41.0 / 21.0);
  WARN("radius errors at t = 200 s: " << err[0] << ", " << err[1] << ", " << err[2] << "; observed order "
                                      << order);
  CHECK(err[1] < err[0]);
  CHECK(err[2] < err[1]);
  // The errors (5 %, 2 %, 1 %) are well above the reference's own 0.3 % (gamma_m 0.6976 vs 0.6955).
  CHECK(order > 1.0);
}

TEST_CASE(
    "Leak-off dominated radial growth: radius within 5 % of the M~ law (Carter's volume balance) once the "
    "efficiency is below 10 %, fluid mass conserved every step",
    "[fracture][radial][leak-off][verification]") {
  // PyFrac's radial M set-up with C_L = 5e-5 m/s^0.5: t_mm~ = (mu'^4 Q^6/(E'^4 C'^18))^(1/7) = 3.9 s;
  // by t = 1000 s the efficiency is ~3 %. The M~ law neglects the stored volume, so the radius is
  // expected slightly below it (by about half the efficiency); 5 % is PyFrac's radius tolerance.
  benchmarks::Setup b = benchmarks::radial_viscosity(5e-5);
  b.controls.step.asymptote = TipAsymptote::universal;
  const Solid& solid = b.solid;
  PlanarFracture sim(solid, b.fluid, b.injection, b.controls, b.start(benchmarks::radial_mesh()));
  double worst_mass = 0;
  // The output times of example 10 --case radial-mt. (With outputs at 100 and 1000 s only, the step
  // from t = 179.9 s fails all 8 attempts with GMRES stalling: a known robustness limit, recorded
  // in docs/fracture.md.)
  for (double t : {1.0, 10.0, 100.0, 1000.0}) {
    sim.advance_to(t, [&](const PlanarFracture& f) {
      worst_mass = std::max(worst_mass, std::abs(f.state().mass_balance_error()));
    });
    const FractureState& s = sim.state();
    const double R = mean_front_radius(s, 0, 0);
    const double Rmt = reference::mt_vertex_radius(1e-3, solid.scaled_leak_off(), s.time);
    const double eff = s.volume() / s.injected_volume;
    WARN("t = " << s.time << " s: R = " << R << " m, M~ " << Rmt << " m (" << R / Rmt - 1 << "), efficiency "
                << eff << ", leaked " << s.leaked_volume / s.injected_volume);
    if (eff < 0.1) {
      CHECK(std::abs(R / Rmt - 1) < 0.05);
      CHECK(s.leaked_volume > 0.8 * s.injected_volume);
    }
  }
  CHECK(sim.state().volume() / sim.state().injected_volume < 0.1);
  CHECK(worst_mass < 1e-10);
}
