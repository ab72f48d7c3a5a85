// The Box geometry: fluid faces and DEM walls describe one box; periodic axes agree.
#include <catch2/catch.hpp>

#include <variant>

#include "proppant/geometry.hpp"

using namespace proppant;
using namespace proppant::geometry;

static_assert(Geometry<Box>);
static_assert(!Geometry<int>);

TEST_CASE("A box with walls on one axis gives the flow no-slip faces and the DEM two facing planes",
          "[geometry][box]") {
  const Box box({Vec3(0.02, 0.01, 0.04),
                 {16, 8, 32},
                 {BoxAxis::periodic, BoxAxis::periodic, BoxAxis::walls},
                 Vec3(0.0, 0.0, -0.01)});
  CHECK(box.grid().spacing(0) == box.grid().spacing(2));
  CHECK(box.boundary().periodic(0));
  CHECK(box.boundary().periodic(1));
  CHECK(std::holds_alternative<cfd::NoSlipWall>(box.boundary()[cfd::Face::z_low]));
  CHECK(std::holds_alternative<cfd::NoSlipWall>(box.boundary()[cfd::Face::z_high]));
  const dem::Domain d = box.dem_domain();
  CHECK(d.periodic(0));
  CHECK(d.periodic(1));
  CHECK(!d.periodic(2));
  CHECK(d.lo().z() == -0.01);
  CHECK(d.hi().z() == 0.03);
  const auto walls = box.walls();
  REQUIRE(walls.size() == 2);
  const auto& low = std::get<dem::PlaneWall>(walls[0]);
  const auto& high = std::get<dem::PlaneWall>(walls[1]);
  // Normals point into the box; a point inside is at positive distance from both.
  const Vec3 inside(0.01, 0.005, 0.0);
  CHECK(low.closest(inside).distance > 0.0);
  CHECK(high.closest(inside).distance > 0.0);
  CHECK(low.closest(inside).distance + high.closest(inside).distance == Approx(0.04));
  CHECK(box.solid_mask().any() == false);
  CHECK(box.insertion_regions().empty());
  CHECK(box.counters().empty());
}

TEST_CASE("A box refuses non-cubic cells, naming the spacing ratio", "[geometry][box][errors]") {
  CHECK_THROWS_WITH(
      Box({Vec3(0.02, 0.01, 0.01), {16, 16, 16}}),
      "Box: spacing_y / spacing_x = 0.5 is outside [1, 1] (cells must be cubes: lengths / cells "
      "equal on every axis)");
  CHECK_THROWS_WITH(Box({Vec3(0.01, 0.01, 0.01), {0, 16, 16}}), "MacGrid: cells_x = 0 is outside [1, inf)");
}
