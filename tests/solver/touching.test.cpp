// Touching spheres resting on a floor and on each other (the checkpoint scenario, 1e6 Pa glass
// spheres of 2 mm in 0.05 Pa s oil, 4 cells per diameter, 1 ms fluid step of 20 DEM sub-steps):
// the coupled run stays physical with every scheme. Before the lubrication force was integrated
// over the interval it is held for (coupling/lubrication.hpp, held_*_force) the sphere resting
// on the floor saw c dt / m ~ 90: its held lubrication force flipped sign every fluid step
// (-2.6e-3 / +1.3e-4 N against a weight of 1.0e-4 N), grew, and the run blew up at step 20
// (FictitiousDomain, interface stencil) / 28 (covered fraction) with pair overlaps passing the
// DEM's 10 % alarm on the way (docs/coupling.md, "touching particles"). Without lubrication
// both weightings ran 120 steps with overlaps below 0.006 r; with the held force 150 steps,
// below 0.0033 r (stencil) / 0.0040 r (covered fraction). Measured here (30 steps): largest
// overlap 0.0027 r (pairs) / 0.0026 r (floor) for FictitiousDomain with and without rotation,
// 0.0034 / 0.0025 r for DirectForcing. The largest handed force reaches 9-10 weights: the held
// lubrication force may stop a sphere's rebound from its initial 1 % floor overlap within one
// fluid step (m v / dt), so its size is not a check; its sign flips were what grew.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "checkpoint_scenario.hpp"

using namespace proppant;

TEMPLATE_LIST_TEST_CASE(
    "Touching spheres on a floor stay at Hertzian overlaps under the held lubrication force",
    "[solver][lubrication][touching]", solver::TestedCombinations) {
  auto s = test::make_checkpoint_run<TestType>();
  const double r = 1e-3, period = 16 * 5e-4;  // checkpoint_box(): periodic x, y
  double worst_pair = 0.0, worst_wall = 0.0;
  while (s.steps() < 30) {
    s.step();
    const auto& P = s.particles();
    for (std::size_t i = 0; i < P.position.size(); ++i) {
      worst_wall = std::max(worst_wall, (P.radius[i] - P.position[i].z()) / r);
      for (std::size_t j = i + 1; j < P.position.size(); ++j) {
        Vec3 d = P.position[j] - P.position[i];
        for (int a = 0; a < 2; ++a) d[a] -= period * std::round(d[a] / period);
        worst_pair = std::max(worst_pair, (P.radius[i] + P.radius[j] - d.norm()) / r);
      }
    }
  }
  INFO(TestType::name() << ": largest overlap / r " << worst_pair << " (pairs), " << worst_wall
                        << " (floor)");
  // Hertz: the submerged weight of one sphere presses a 1e6 Pa pair ~0.2 % of r together; 2 %
  // is a fifth of the DEM's 10 % alarm and 6-7x the measured values.
  CHECK(worst_pair < 0.02);
  CHECK(worst_wall < 0.02);
}
