// Fuzz: invalid analysis parameter sets (the jamming detector's BridgeParams) are rejected
// with a proppant::Error naming the parameter, both by bridge_present() and by JamDetector.
#include "param_fuzz.hpp"
#include "proppant/analysis/jamming.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/geometry/branched_slot.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant;
using namespace proppant::analysis;

TEST_CASE("Fuzz: invalid BridgeParams are rejected, naming the parameter", "[fuzz][analysis]") {
  geometry::BranchedSlot::Params gp;
  gp.cells_per_diameter = 1;  // the grid is not used: the walls and domain only
  const geometry::BranchedSlot slot(gp);
  const auto walls = slot.walls();
  const auto domain = slot.dem_domain();
  const dem::ParticleSet none;
  ParamFuzz<BridgeParams> fuzz("BridgeParams", {});
  fuzz.positive("speed_threshold", &BridgeParams::speed_threshold)
      .in_range("contact_tolerance", &BridgeParams::contact_tolerance, 0.0, 1.0)
      .non_negative("window", &BridgeParams::window);
  fuzz.run([&](const BridgeParams& p) { (void)bridge_present(none, domain, walls[2], walls[3], p); });
  fuzz.run([&](const BridgeParams& p) { JamDetector(walls[2], walls[3], p); });
}
