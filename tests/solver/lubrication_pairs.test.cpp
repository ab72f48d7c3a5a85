// The lubrication pair search of the solver: the cell-list path finds exactly the pairs of the
// direct O(N^2) search, with the same minimum-image separations (periodic and walled axes).
#include <catch2/catch.hpp>

#include <map>
#include <utility>

#include "proppant/core/rng.hpp"
#include "proppant/solver/detail/lubrication_pairs.hpp"

using namespace proppant;

TEST_CASE("Lubrication pairs from the cell list are exactly those of the direct search",
          "[solver][lubrication]") {
  // 400 spheres of radius 1 in a 40 x 40 x 12 box, periodic in x and y, open in z, packed
  // densely enough that many gaps fall below the reach 0.5.
  const dem::Domain dom(Vec3(0, 0, 0), Vec3(40, 40, 12),
                        {dem::Boundary::periodic, dem::Boundary::periodic, dem::Boundary::open});
  Rng rng(3);
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int k = 0; k < 400; ++k) {
    x.emplace_back(40 * rng.uniform(), 40 * rng.uniform(), 1 + 10 * rng.uniform());
    r.push_back(0.8 + 0.4 * rng.uniform());
  }
  const double reach = 0.5;
  std::map<std::pair<std::size_t, std::size_t>, Vec3> listed;
  dem::NeighbourList scratch;
  solver::detail::for_lubrication_pairs(x, r, dom, reach, scratch,
                                        [&](std::size_t i, std::size_t j, const Vec3& s) {
                                          listed[{i, j}] = s;
                                        });
  std::map<std::pair<std::size_t, std::size_t>, Vec3> direct;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const Vec3 s = dom.separation(x[j], x[i]);
      if (s.norm() - r[i] - r[j] < reach) direct[{i, j}] = s;
    }
  INFO(direct.size() << " pairs by the direct search, " << listed.size() << " from the cell list");
  REQUIRE(direct.size() > 50);  // the test exercises many pairs, some across the periodic faces
  CHECK(listed.size() == direct.size());
  for (const auto& [key, s] : direct) {
    const auto it = listed.find(key);
    REQUIRE(it != listed.end());
    CHECK((it->second - s).norm() == 0.0);
  }
  // The direct path (a few particles) visits the same way.
  std::vector<Vec3> x5(x.begin(), x.begin() + 5);
  std::vector<double> r5(r.begin(), r.begin() + 5);
  int few = 0;
  solver::detail::for_lubrication_pairs(x5, r5, dom, 100.0, scratch,
                                        [&](std::size_t, std::size_t, const Vec3&) { ++few; });
  CHECK(few == 10);
}
