// Validation holes of issue 10: elements that bypass make(), partly overlapping coplanar
// elements, GMRES on a singular operator, and the physical range of the Poisson ratio.
#include <catch2/catch.hpp>

#include <cmath>
#include <type_traits>
#include <vector>

#include "proppant/ddm.hpp"

using namespace proppant;
using namespace proppant::ddm;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

// Before: a public aggregate, so RectangularElement{centre, frame, 0.0, 1.0} (zero size) or a
// non-orthonormal frame compiled and gave inf/NaN influences. Now its fields are private.
static_assert(!std::is_aggregate_v<RectangularElement>);
static_assert(!std::is_constructible_v<RectangularElement, Vec3, Mat3, double, double>);

TEST_CASE("A rectangular element can only be built valid: make(), the default, or translated()",
          "[ddm][validation]") {
  const RectangularElement d;
  CHECK(d.area() == 1.0);
  CHECK((d.frame() - Mat3::Identity()).norm() == 0.0);
  CHECK_THROWS_WITH(RectangularElement::make(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), 0.0, 1.0),
                    "RectangularElement: half_length = 0 is outside (0, inf)");
  CHECK_THROWS_WITH(RectangularElement::make(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), 1.0, NAN),
                    Catch::Contains("half_height"));
  // Axes orthogonal to 1e-10 are made exactly orthonormal (frame^T frame = I to round-off).
  const auto e = RectangularElement::make(Vec3(1, 2, 3), Vec3(2, 0, 1e-11), Vec3(0, 0, 3), 1.0, 0.5);
  CHECK((e.frame().transpose() * e.frame() - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-15);
  const auto f = e.translated(Vec3(0, 10, 0));
  CHECK((f.centre() - Vec3(1, 12, 3)).norm() < 1e-15);
  CHECK((f.frame() - e.frame()).norm() < 1e-15);
  CHECK_THROWS_AS(e.translated(Vec3(INFINITY, 0, 0)), InvalidParameter);
}

TEST_CASE("Partly overlapping coplanar elements are rejected, elements sharing an edge are not",
          "[ddm][validation]") {
  const ElasticMedium rock(1e10, 0.25);
  auto sq = [](double x, double y, double angle_deg = 0.0) {
    const double t = angle_deg * pi / 180;
    return RectangularElement::make(Vec3(x, y, 0), Vec3(std::cos(t), std::sin(t), 0),
                                    Vec3(-std::sin(t), std::cos(t), 0), 1.0, 1.0);
  };
  // Centres 1.5 apart with half-size 1: neither centre is on the other element, but they
  // overlap on a 0.5 x 2 strip (the old centre-only check let this through).
  CHECK_THROWS_WITH(assemble_influence_matrix({sq(0, 0), sq(1.5, 0)}, rock),
                    Catch::Contains("lie in one plane and overlap"));
  CHECK_THROWS_WITH(assemble_influence_matrix({sq(0, 0), sq(1.5, 1.5, 45.0)}, rock),
                    Catch::Contains("lie in one plane and overlap"));
  // Sharing an edge, sharing a corner, or parallel planes 1e-3 apart: fine.
  CHECK_NOTHROW(assemble_influence_matrix({sq(0, 0), sq(2, 0)}, rock));
  CHECK_NOTHROW(assemble_influence_matrix({sq(0, 0), sq(2, 2)}, rock));
  CHECK_NOTHROW(assemble_influence_matrix({sq(0, 0), sq(0.5, 0).translated(Vec3(0, 0, 1e-3))}, rock));
  // A rotated neighbour that just touches a corner: separating axis along its own edge.
  CHECK_NOTHROW(assemble_influence_matrix({sq(0, 0), sq(1 + std::sqrt(2.0), 0, 45.0)}, rock));
}

TEST_CASE("GMRES on a singular operator stops at the breakdown with a finite iterate, not NaN",
          "[ddm][solvers][validation]") {
  // A = [[0, 1], [0, 0]], b = (1, 0): A b = 0, so the Krylov space {b} is invariant and A is
  // singular on it. Before: hypot(0, 0) = 0 gave 0/0 = NaN rotations, a NaN iterate and a
  // ConvergenceError about a NaN residual. Now: x = 0 (the best iterate), converged = false.
  MatX A(2, 2);
  A << 0.0, 1.0, 0.0, 0.0;
  VecX b(2);
  b << 1.0, 0.0;
  VecX x;
  GmresResult r;
  REQUIRE_NOTHROW(r = gmres(DenseOperator{&A}, b, x, GmresParams{1e-12, 10, 100}));
  CHECK_FALSE(r.converged);
  CHECK(x.allFinite());
  CHECK_THAT(r.relative_residual, WithinAbs(1.0, 1e-15));
  // A consistent singular system still converges: diag(1, 0) x = (1, 0).
  A << 1.0, 0.0, 0.0, 0.0;
  VecX y;
  const GmresResult r2 = gmres(DenseOperator{&A}, b, y, GmresParams{1e-12, 10, 100});
  CHECK(r2.converged);
  CHECK_THAT(y[0], WithinRel(1.0, 1e-14));
}

TEST_CASE("Poisson ratio: the whole stable range (-1, 0.5) is accepted and obeys the (1 - nu)/G scaling",
          "[ddm][validation]") {
  CHECK_NOTHROW(ElasticMedium(1e10, -0.5));
  CHECK_NOTHROW(ElasticMedium(1e10, -0.999));
  CHECK_THROWS_WITH(ElasticMedium(1e10, -1.0), "ElasticMedium: poisson_ratio = -1 is outside (-1, 0.5)");
  CHECK_THROWS_WITH(ElasticMedium(1e10, 0.5), "ElasticMedium: poisson_ratio = 0.5 is outside (-1, 0.5)");
  // Planar crack under uniform pressure: w ~ (1 - nu)/G exactly (section 7.3.6), auxetic too.
  const CoplanarGrid g{12, 5, 1.0, 1.0};
  auto planar_width = [&](double G, double nu) {
    const CoplanarOperator op(g, {G, nu});
    const CoplanarOpeningSystem sys{&op, std::vector<char>(static_cast<std::size_t>(g.size()), 1)};
    VecX d3;
    REQUIRE(gmres(sys, VecX::Constant(g.size(), -1e6), d3, GmresParams{1e-13, 100, 2000},
                  JacobiPreconditioner(sys.diagonal()))
                .converged);
    return -d3[6 + 12 * 2];
  };
  CHECK_THAT(planar_width(1e10, -0.5) / planar_width(1e10 * 0.75 / 1.5, 0.25), WithinRel(1.0, 1e-10));
  // Shear and normal tractions of one element stay finite and keep their sign for nu < 0.
  const UnitStresses s = element_unit_stresses(Vec3(0.3, -0.2, 0.7), 1.0, 1.0, ElasticMedium(1e10, -0.5));
  for (const auto& m : s) CHECK(m.allFinite());
  CHECK(coplanar_unit_tractions(0, 0, 1, 1, ElasticMedium(1e10, -0.5)).s13_from_d1 > 0);
}
