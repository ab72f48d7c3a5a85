// Contact bookkeeping (dem/detail/contact_history.hpp): histories follow their pair through a
// renumbering (with the sign flipped when the pair's order flips) and through a rebuild.
#include <catch2/catch.hpp>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;

TEST_CASE("A renumbering carries each touching pair's history to the same pair, flipped when reordered",
          "[dem][history]") {
  ParticleSet P;
  const Material m{};
  for (int k = 0; k < 4; ++k) {
    ParticleSpec s;
    s.position = Vec3(k * 3.9e-4, 0, 0);  // a chain: 0-1, 1-2, 2-3 touch
    P.add(s, m);
  }
  const Domain dom(Vec3::Constant(-1e-2), Vec3::Constant(1e-2));
  dem::detail::ContactHistory h;
  h.rebuild(P, dom, 1e-4, 0, [](std::size_t, std::size_t) { return 1.0; });
  REQUIRE(h.list.neighbour.size() == 3);
  for (std::size_t e = 0; e < 3; ++e) h.pair[e] = Vec3(double(e + 1), 0, 0);  // 0-1: 1, 1-2: 2, 2-3: 3
  // remove particle 1, reverse the others: old 0 -> 2, 2 -> 1, 3 -> 0
  h.remap({2, -1, 1, 0});
  REQUIRE(h.list.neighbour.size() == 1);  // only 2-3 survives, now as (0, 1)
  CHECK(h.list.offset[1] - h.list.offset[0] == 1);
  CHECK(h.list.neighbour[0] == 1);
  CHECK(h.pair[0] == Vec3(-3, 0, 0));  // order flipped: sign reversed
  // a rebuild of the renumbered set keeps it
  ParticleSet Q;
  for (double x : {3 * 3.9e-4, 2 * 3.9e-4, 0.0}) {
    ParticleSpec s;
    s.position = Vec3(x, 0, 0);
    Q.add(s, m);
  }
  h.rebuild(Q, dom, 1e-4, 0, [](std::size_t, std::size_t) { return 1.0; });
  REQUIRE(h.list.neighbour.size() == 1);
  CHECK(h.pair[0] == Vec3(-3, 0, 0));
}
