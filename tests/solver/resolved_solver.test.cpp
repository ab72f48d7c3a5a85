// The composed resolved solver: its name, the order of one coupled step, the momentum balance
// of the coupling (what the fluid gives, the particle takes), and the parameter checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>

#include "proppant/solver.hpp"

using namespace proppant;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// A sphere of 6 cells per diameter in a periodic 16^3 box of water-like fluid (mu = 1e-3,
// rho_f = 1000) at 2 x its density: 1 mm box cell, D = 6 mm.
template <class Solver>
Solver make_settling(double rho_p = 2000.0) {
  geometry::Box box(
      {Vec3(0.016, 0.016, 0.016),
       {16, 16, 16},
       {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::periodic}});
  typename Solver::Params p;
  p.flow.density = 1000.0;
  p.flow.max_time_step = 2e-3;
  p.dem.time_step = 1e-4;
  p.dem.time_step_check = dem::TimeStepCheck::allow_unsafe;  // no contacts in this test
  dem::Material m;
  m.density = rho_p;
  Solver s(box, rheology::Newtonian({1e-3}), {m}, p);
  dem::ParticleSpec sp;
  sp.position = Vec3(0.008, 0.008, 0.008);
  sp.radius = 0.003;
  s.add_particle(sp);
  return s;
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("A resolved solver is named after its four policies and steps both clocks together",
                        "[solver]", solver::TestedCombinations) {
  TestType s = make_settling<TestType>();
  CHECK(TestType::name().find("ResolvedSolver<Newtonian, HertzMindlin, ") == 0);
  CHECK(TestType::name().find(TestType::Coupling::name()) != std::string::npos);
  CHECK(TestType::name().find(", Box>") != std::string::npos);
  const double dt = s.step();
  CHECK(s.steps() == 1);
  CHECK(s.last_plan().substeps == 20);  // 2e-3 / 1e-4
  CHECK_THAT(dt, WithinRel(2e-3, 1e-12));
  CHECK_THAT(s.dem().time(), WithinRel(s.time(), 1e-12));
  // The particle has started to fall: gravity, buoyancy and the held fluid force acted.
  CHECK(s.particles().velocity[0].z() < 0.0);
  CHECK(s.flow().relative_divergence() < 1e-8);
}

TEST_CASE("The fluid gains the momentum the particle loses to it (periodic box)", "[solver][coupling]") {
  // In a periodic box the flow step and the projections conserve the fluid's momentum, so its
  // momentum changes only by the imposition, and the scheme gives the particle the opposite
  // (minus the inner fluid's own change). Balance after K steps at fixed dt (telescoping the
  // one-step hold):  P_fluid + m v + F_h^K dt - (P_in^K - P_in^0) = (m - rho_f V) g T,
  // with P_in the inner fluid's momentum after the last imposition (P_in^0 = 0: fluid at rest).
  // Exact up to round-off: tolerance 1e-9 of the weight impulse.
  using Solver = solver::SeedSettlingSphere;
  Solver s = make_settling<Solver>(2000.0);
  const int steps = 10;
  for (int k = 0; k < steps; ++k) s.step();
  const auto& P = s.particles();
  const double T = s.time(), rho = 1000.0, a = 0.003, V = 4.0 / 3.0 * pi * a * a * a;
  double pz = 0.0;
  const auto& w = s.flow().velocity(2);
  for (Index k = 0; k < 16; ++k)
    for (Index j = 0; j < 16; ++j)
      for (Index i = 0; i < 16; ++i) pz += rho * w(i, j, k) * 1e-9;
  const double m = P.mass[0], vz = P.velocity[0].z();
  const double g = -gravity_acceleration;
  // External force = F_h - rho V g (buoyancy added by the solver).
  const double fh = P.external_force[0].z() + rho * V * g;
  const double p_in = s.coupling().inner_momentum(P.id[0]).z();
  const double lhs = pz + m * vz + fh * 2e-3 - p_in;
  const double rhs = (m - rho * V) * g * T;
  INFO("fluid " << pz << ", particle " << m * vz << ", balance " << lhs << " vs " << rhs);
  CHECK_THAT(lhs, WithinRel(rhs, 1e-9));
  // The inner fluid moves with the particle, but not rigidly: the blended faces carry fluid.
  CHECK(std::abs(p_in / (rho * V * vz) - 1.0) < 0.3);
}

TEST_CASE("Observers see the initial state and every step, scheduled ones fire on their clock", "[solver]") {
  using Solver = solver::TenCateSettlingSphere;
  Solver s = make_settling<Solver>();
  int all = 0, timed = 0, stepped = 0;
  std::vector<double> times;
  auto obs = std::tuple{[&](const Solver&, double t) {
                          ++all;
                          times.push_back(t);
                        },
                        solver::every(4e-3, [&](const Solver&, double) { ++timed; }),
                        solver::every_steps(3, [&](const Solver&, double) { ++stepped; })};
  s.run(2e-2, obs);  // 10 steps of 2 ms
  CHECK(s.steps() == 10);
  CHECK(all == 11);
  CHECK(times.front() == 0.0);
  CHECK(timed == 6);    // t = 0, 4, 8, 12, 16, 20 ms
  CHECK(stepped == 4);  // steps 0, 3, 6, 9
  solver::ObserverList<Solver> list;
  int n = 0;
  list.add([&](const Solver&, double) { ++n; }).add([&](const Solver&, double) { ++n; });
  auto one = std::tuple{list};
  s.run(2.4e-2, one);
  CHECK(n == 2 * 3);  // initial + 2 steps, two observers
}

TEST_CASE("Resolved-solver parameters are checked at construction", "[solver][errors]") {
  using Solver = solver::TenCateSettlingSphere;
  Solver::Params p;
  CHECK_THROWS_WITH(
      Solver(geometry::Box{}, rheology::Newtonian({1e-3}), {dem::Material{}}, p),
      "ResolvedSolver: flow.max_time_step = inf is outside (0, inf) (a coupled run from rest needs "
      "an upper bound on the fluid step)");
  p.flow.max_time_step = 1e-3;
  p.lubrication.cutoff_cells = 0.0;
  CHECK_THROWS_WITH(Solver(geometry::Box{}, rheology::Newtonian({1e-3}), {dem::Material{}}, p),
                    "Lubrication: cutoff_cells = 0 is outside (0, inf) when cutoff_radii = 0");
}
