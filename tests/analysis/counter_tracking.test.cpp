// Counter-1 tracking for Figure 6.7 (analysis/counter_tracking.hpp, dissertation 6.3.3):
// constructed trajectories with known answers. Particles cross the plane x = x_c between two
// samples and are later removed either beyond the branch-side wall (y > W1: into the branch) or
// inside the main slot (counter 2); the tracker must record each crossing once, with the state
// at the first sample past the plane, and join it with the right fate.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "proppant/analysis/counter_tracking.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

using namespace proppant;
using namespace proppant::analysis;

namespace {
// The three arrays the tracker reads (as dem::ParticleSet has them); removal is erase.
struct Particles {
  std::vector<std::uint64_t> id;
  std::vector<Vec3> position, velocity;
  void add(double x, double y) {
    id.push_back(id.size());
    position.emplace_back(x, y, 1e-4);
    velocity.emplace_back(0.1, 0.0, 0.0);
  }
  void remove_ids_up_to(std::uint64_t last) {
    for (std::size_t i = id.size(); i-- > 0;)
      if (id[i] <= last) {
        id.erase(id.begin() + static_cast<std::ptrdiff_t>(i));
        position.erase(position.begin() + static_cast<std::ptrdiff_t>(i));
        velocity.erase(velocity.begin() + static_cast<std::ptrdiff_t>(i));
      }
  }
};
}  // namespace

TEST_CASE("CounterOneTracker records each counter-1 crossing once and joins it with its fate",
          "[analysis][counter_tracking]") {
  const double xc = 1e-3, w1 = 4e-3;
  CounterOneTracker tr(xc, w1);
  Particles P;
  P.add(0.9e-3, 3.5e-3);  // id 0: crosses near the branch wall, goes into the branch
  P.add(0.9e-3, 0.5e-3);  // id 1: crosses near the far wall, leaves by counter 2
  P.add(0.5e-3, 2.0e-3);  // id 2: never reaches the plane
  P.add(1.2e-3, 2.0e-3);  // id 3: starts past the plane: not a crossing
  tr.sample(0.0, P);
  CHECK(tr.crossings().empty());
  P.position[0][0] = 1.05e-3;
  P.velocity[0] = Vec3(0.2, 0.05, 0.0);
  P.position[1][0] = 1.0e-3;  // exactly on the plane counts (x >= x_c)
  tr.sample(1e-3, P);
  REQUIRE(tr.crossings().size() == 2);
  CHECK(tr.crossings()[0].id == P.id[0]);
  CHECK(tr.crossings()[0].time == 1e-3);
  CHECK(tr.crossings()[0].position[1] == 3.5e-3);
  CHECK(tr.crossings()[0].velocity[1] == 0.05);
  CHECK(tr.crossings()[1].id == P.id[1]);
  // Moving on, back and forth across the plane again: still one crossing each.
  P.position[0] = Vec3(1.5e-3, 4.5e-3, 1e-4);  // into the branch (y > W1)
  P.position[1][0] = 0.95e-3;
  tr.sample(2e-3, P);
  P.position[1][0] = 1.3e-3;
  tr.sample(3e-3, P);
  CHECK(tr.crossings().size() == 2);
  CHECK(tr.crossings()[0].fate == CrossingFate::unresolved);
  // Counter 3 deletes particle 0 (last seen in the branch), counter 2 deletes particle 1.
  P.remove_ids_up_to(1);
  tr.sample(4e-3, P);
  CHECK(tr.crossings()[0].fate == CrossingFate::branch);
  CHECK(tr.crossings()[1].fate == CrossingFate::main);
  // The subset PTC: one of the two into the branch at beta 0.25 -> 2.
  const SubsetPtc s = tr.subset_ptc(200, 0.25);
  CHECK(s.counted == 2);
  CHECK(s.branch == 1);
  CHECK(s.ptc == Approx(2.0).epsilon(1e-14));
  CHECK(tr.subset_ptc(1, 0.25).ptc == Approx(4.0).epsilon(1e-14));
  CHECK_THROWS_AS(tr.subset_ptc(10, 0.0), InvalidParameter);
}
