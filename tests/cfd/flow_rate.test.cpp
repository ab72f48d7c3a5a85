// The flow-rate controller with solids (issue 9, defect 4): the target bulk velocity in the step
// the controller acts, whatever blocks the flow.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
// A slot formed by the mask (walls normal to y, 2 solid cells each side) with a sphere in it,
// in a periodic 16 x 12 x 12 box (h = 1/12).
SolidMask slot_with_sphere(const MacGrid& grid) {
  const SignedDistance walls = complement(slab_distance(Vec3(0, 0.5, 0), Vec3(0, 1, 0), 8.0 / 12.0));
  const Vec3 c(0.6, 0.5, 0.5);
  return SolidMask(grid, unite(walls, [c](const Vec3& x) { return (x - c).norm() - 0.2; }));
}
}  // namespace

TEST_CASE("The flow-rate controller holds the bulk velocity to 1e-10 in every step of a masked 3D slot",
          "[cfd][drive][flow-rate][solid]") {
  // Before the controller used the projected response to a unit gradient (the correction was
  // added before the masked projection, which takes part of it back), this set-up gave bulk
  // velocities 0.9781, 1.0115, 1.0029, 1.0005, 1.0002, 1.0001, ... against 1 (the 12^3
  // box with a sphere: 0.939, 0.994, 1.023, ..., settled after ~30 steps).
  const MacGrid grid({16, 12, 12}, Vec3(16.0 / 12.0, 1.0, 1.0));
  for (const SolidTreatment treatment : {SolidTreatment::exact, SolidTreatment::immersed}) {
    INFO((treatment == SolidTreatment::exact ? "exact" : "immersed") << " treatment");
    FlowParams p;
    p.density = 1.0;
    p.solid_treatment = treatment;
    IncompressibleFlow flow(grid, BoxBoundary{}, rheology::Newtonian({0.05}), p, slot_with_sphere(grid));
    flow.set_drive(FlowRateControl{0, 1.0});
    double worst = 0.0;
    for (int s = 0; s < 30; ++s) {
      flow.step(0.02);  // Courant ~0.4 with the sphere's acceleration of the flow
      worst = std::max(worst, std::abs(flow.bulk_velocity(0) - 1.0));
      CHECK(flow.relative_divergence() <= 1e-12);
    }
    INFO("worst |<u> - 1| = " << worst);
    CHECK(worst <= 1e-10);
    // The controller's gradient is the one that drives that flow: the same slot under the
    // steady gradient the controller settles to, started from rest, carries the target bulk
    // velocity (both runs 12 s: steady to ~1e-6, the slowest viscous mode decays as e^{-t / 0.9 s}).
    for (int s = 0; s < 570; ++s) flow.step(0.02);
    const double g_steady = flow.driving_pressure_gradient()[0];
    IncompressibleFlow free_run(grid, BoxBoundary{}, rheology::Newtonian({0.05}), p, slot_with_sphere(grid));
    free_run.set_drive(MeanPressureGradient{Vec3(g_steady, 0, 0)});
    for (int s = 0; s < 600; ++s) free_run.step(0.02);
    INFO("steady G = " << g_steady << ", bulk under that G = " << free_run.bulk_velocity(0));
    CHECK_THAT(free_run.bulk_velocity(0), Catch::Matchers::WithinRel(1.0, 1e-5));
  }
}

TEST_CASE("The flow-rate controller is exact in every step of an unmasked slot and an immersed moving body",
          "[cfd][drive][flow-rate]") {
  const MacGrid grid({16, 12, 12}, Vec3(16.0 / 12.0, 1.0, 1.0));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  p.solid_treatment = SolidTreatment::immersed;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({0.05}), p);
  flow.set_drive(FlowRateControl{0, 1.0});
  double worst = 0.0;
  for (int s = 0; s < 40; ++s) {
    if (s >= 20) {  // from step 20 a sphere moves across the slot, its mask replaced every step
      const Vec3 c(0.3 + 0.01 * (s - 20), 0.5, 0.5);
      flow.set_solid_mask(SolidMask(grid, [c](const Vec3& x) { return (x - c).norm() - 0.2; }),
                          [](const Vec3&) { return Vec3(0.5, 0.0, 0.0); });
    }
    flow.step(0.02);
    worst = std::max(worst, std::abs(flow.bulk_velocity(0) - 1.0));
  }
  INFO("worst |<u> - 1| = " << worst);
  CHECK(worst <= 1e-10);
}
