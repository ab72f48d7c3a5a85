// The contact (non-penetration) solve: Lemke's method on the contact LCP over the acute-angle
// range, its infeasibility certificate, and Coulomb friction against the plane-strain
// (mode II) closed-crack solution.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "proppant/ddm.hpp"

using namespace proppant;
using namespace proppant::ddm;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// The probe of issue 10: element size H1/12, L3 = 24.384 m, p = 1.413e7 Pa.
struct Probe {
  FractureNetwork net;
  MatX A;
  explicit Probe(double angle_deg) {
    NaturalFractureCrossing::Params p;
    p.element_size = p.hydraulic_height / 12;
    p.natural_length = 24.384;
    p.angle_deg = angle_deg;
    net = NaturalFractureCrossing::build(p);
    A = assemble_influence_matrix(net.elements, ElasticMedium(1.06e10, 0.25));
  }
  VecX rhs(double sigma_Hmax) const {
    return traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.413e7),
                                       RemoteStress{1.379e7, sigma_Hmax, 2.0e7});
  }
};
}  // namespace

TEST_CASE(
    "Frictionless contact from 15 to 90 deg over the chapter 7 sigma_Hmax sweep: a verified solution "
    "or a stated failure, never a cycle",
    "[ddm][contact]") {
  // Chapter 7's sigma_Hmax = 2000, 2025, 2050, 2075 psi, plus 1.414e7 Pa (the probe's onset).
  const std::vector<double> sweep{1.379e7, 1.396e7, 1.413e7, 1.414e7, 1.431e7};
  int solved = 0, failed = 0;
  for (double angle : {15.0, 30.0, 45.0, 60.0, 75.0, 90.0}) {
    const Probe pr(angle);
    const auto mask = pr.net.natural_mask();
    for (double sH : sweep) {
      INFO("angle " << angle << " deg, sigma_Hmax " << sH << " Pa");
      const VecX b = pr.rhs(sH);
      try {
        const auto s = solve_with_non_penetration(pr.A, b, mask);
        const VecX& D = s.displacement_discontinuity;
        const ContactResiduals c = contact_residuals(pr.A * D, b, mask, D);
        CHECK(c.negative_opening == 0.0);     // w >= 0 exactly (closed: w = 0)
        CHECK(c.negative_pressure <= 1e-12);  // p_c >= 0 to round-off
        CHECK(c.complementarity <= 1e-10);    // w p_c = 0, relative
        CHECK(c.equilibrium <= 1e-10);        // open rows and shear rows hold
        for (Index i = 0; i < pr.net.size(); ++i)
          if (s.closed[static_cast<std::size_t>(i)]) CHECK(s.contact_pressure[i] >= 0.0);
        ++solved;
      } catch (const ConvergenceError& e) {
        // Only at acute angles, where the collocation operator is indefinite (docs/ddm.md).
        CHECK(angle < 45.0);
        CHECK_THAT(e.what(), Catch::Contains("negative diagonal of the contact Schur complement"));
        ++failed;
      }
    }
  }
  WARN("frictionless contact: " << solved << " solved, " << failed << " without a solution found");
  CHECK(solved >= 20);  // every case at 45-90 deg, and most at 15-30 deg
}

TEST_CASE(
    "The acute-angle probe: the contact Schur complement is indefinite and the failure is reported "
    "in finitely many pivots",
    "[ddm][contact]") {
  // Issue 10's probe: 30 deg, sigma_Hmax = 1.414e7 Pa. The old active set cycled for 3000
  // iterations; Lemke stops on a ray after a few pivots and says why.
  const Probe pr(30.0);
  const auto mask = pr.net.natural_mask();
  std::vector<Index> C, F;
  for (Index i = 0; i < pr.net.size(); ++i)
    for (Index k = 0; k < 3; ++k) (mask[static_cast<std::size_t>(i)] && k == 2 ? C : F).push_back(3 * i + k);
  const MatX S = pr.A(C, C) - pr.A(C, F) * pr.A(F, F).partialPivLu().solve(pr.A(F, C));
  int negative = 0;
  for (Index i = 0; i < S.rows(); ++i) negative += S(i, i) < 0;
  CHECK(S.rows() == 48);
  CHECK(negative == 24);  // the NF elements next to the intersection
  CHECK_THROWS_WITH(solve_with_non_penetration(pr.A, pr.rhs(1.414e7), mask),
                    Catch::Contains("24 of 48 elements that may close have a negative diagonal"));
  // Just below the onset the same geometry solves (the old method did too): same solution.
  const auto s = solve_with_non_penetration(pr.A, pr.rhs(1.413e7), mask);
  CHECK(s.lemke_pivots < 20);
}

TEST_CASE("Where no opening field keeps every contact pressure non-negative, the error proves it",
          "[ddm][contact]") {
  // 15 deg, sigma_Hmax = 1.431e7 Pa: the phase-one programme min t s.t. q + S w + t >= 0, w >= 0
  // has t* > 0, so the LCP has no solution for any method.
  const Probe pr(15.0);
  CHECK_THROWS_WITH(solve_with_non_penetration(pr.A, pr.rhs(1.431e7), pr.net.natural_mask()),
                    Catch::Contains("the discrete contact problem has no solution"));
  // A tiny LCP with a non-P (but strictly copositive) matrix, det M < 0, two solutions:
  // Lemke finds one.
  MatX M(2, 2);
  M << 1.0, 2.0, 3.0, 1.0;
  VecX q(2);
  q << -1.0, -1.0;
  const auto r = ddm::detail::lemke(M, q);
  REQUIRE(r.solved);
  CHECK(r.y.minCoeff() >= -1e-14);
  CHECK(r.z.minCoeff() >= 0.0);
  CHECK(std::abs(r.z.dot(r.y)) <= 1e-14);
  // And an infeasible one: y1 = -1 - z1 - z2 < 0 for every z >= 0.
  M << -1.0, -1.0, 0.0, 1.0;
  CHECK_FALSE(ddm::detail::lemke(M, q).solved);
  CHECK_THAT(ddm::detail::infeasibility_shift(M, q), WithinRel(1.0, 1e-12));
}

namespace {
// A closed plane-strain strip crack: length L along Z (long), height H across (short, along
// h = (cos beta, sin beta, 0)), normal (-sin beta, cos beta, 0); dry (p = 0) under
// sigma_Hmax along X and sigma_hmin along Y: sigma_n = sH sin^2 + sh cos^2 closes it and
// tau = (sH - sh) sin cos drives slip across the height (mode II).
struct StripCrack {
  double H = 10, L = 40, beta = pi / 6, G = 1.0e10, nu = 0.25;
  double sH = 2.0e7, sh = 1.0e7;
  int n = 8;  // elements across H
  std::vector<RectangularElement> els;
  MatX A;
  VecX b;
  StripCrack() {
    const double h = H / n;
    const int m = static_cast<int>(std::lround(L / h));
    const Vec3 e2(std::cos(beta), std::sin(beta), 0.0);
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < n; ++j)
        els.push_back(RectangularElement::make(Vec3(0, 0, (k + 0.5) * h) + ((j + 0.5) * h - H / 2) * e2,
                                               Vec3::UnitZ(), e2, h / 2, h / 2));
    A = assemble_influence_matrix(els, ElasticMedium(G, nu));
    b = traction_boundary_condition(els, std::vector<double>(els.size(), 0.0), RemoteStress{sh, sH, 2.0e7});
  }
  double sigma_n() const { return sH * std::pow(std::sin(beta), 2) + sh * std::pow(std::cos(beta), 2); }
  double tau() const { return (sH - sh) * std::sin(beta) * std::cos(beta); }
  Index mid(int j) const { return static_cast<Index>(els.size() / 2 / n * n + j); }  // mid-length column
};
}  // namespace

TEST_CASE(
    "Coulomb friction on a closed strip crack: stick below mu sigma_n, slip driven by tau - mu sigma_n "
    "above it (plane-strain mode II)",
    "[ddm][contact][friction]") {
  // Reference: on a planar crack the slip does not change the normal traction, so the contact
  // pressure stays sigma_n and the friction traction mu sigma_n everywhere on a slipping crack;
  // the slip is that of a crack loaded by the shear tau - mu sigma_n (plane strain, long strip):
  // delta(x) = 2 (1 - nu) / G (tau - mu sigma_n) sqrt(c^2 - x^2) (the mode II twin of (7.8)).
  const StripCrack c;
  const std::vector<char> all(c.els.size(), 1);
  REQUIRE(c.tau() > 0.3 * c.sigma_n());
  REQUIRE(c.tau() < 0.4 * c.sigma_n());
  // Coulomb mu = 0.3: slips across the height with tau - 0.3 sigma_n; along Z (no remote shear)
  // it sticks. Reference on the same mesh: the linear solve with only D2 free and the driving
  // shear reduced to tau - mu sigma_n (exact to round-off, because slip on a planar crack does
  // not change its normal traction: sigma_33 <- D1, D2 vanishes on the plane).
  const auto slip = solve_with_non_penetration(c.A, c.b, all, DenseLuSolver{}, CoulombContact{0.3});
  const auto stick = solve_with_non_penetration(c.A, c.b, all, DenseLuSolver{}, CoulombContact{0.4});
  const double ratio = (c.tau() - 0.3 * c.sigma_n()) / c.tau();
  std::vector<char> only_d2(static_cast<std::size_t>(c.A.rows()), 0);
  for (std::size_t i = 0; i < c.els.size(); ++i) only_d2[3 * i + 1] = 1;
  VecX ref;
  DenseLuSolver{}.solve(c.A, ratio * c.b, only_d2, ref);
  CHECK((slip.displacement_discontinuity - ref).norm() <= 1e-9 * ref.norm());
  CHECK(stick.displacement_discontinuity.norm() == 0.0);  // |tau| < 0.4 sigma_n: no slip at all
  for (std::size_t i = 0; i < c.els.size(); ++i) {
    CHECK(slip.closed[i]);
    CHECK_THAT(slip.contact_pressure[static_cast<Index>(i)], WithinRel(c.sigma_n(), 1e-9));
  }
  // Against the plane-strain solution at the centre (constant elements over-predict there by
  // ~0.5/n, as in the Sneddon test; L/H = 4 adds a small finite-length deficit).
  const double zc = 0.5 * c.H / c.n;
  const double delta_c =
      2 * (1 - c.nu) / c.G * (c.tau() - 0.3 * c.sigma_n()) * std::sqrt(c.H * c.H / 4 - zc * zc);
  const double err = std::abs(slip.displacement_discontinuity[3 * c.mid(c.n / 2) + 1]) / delta_c - 1;
  WARN("Coulomb slip at the centre vs plane-strain mode II (n = 8): relative error " << err);
  CHECK(std::abs(err) < 0.6 / c.n);
  // Conditions everywhere: |tau| <= mu p_c, w = 0, p_c >= 0.
  const ContactResiduals r = contact_residuals(c.A * slip.displacement_discontinuity, c.b, all,
                                               slip.displacement_discontinuity, 0.3);
  CHECK(r.worst() <= 1e-10);
  CHECK_THROWS_WITH(CoulombContact{-0.1}.friction_coefficient(),
                    "CoulombContact: mu = -0.1 is outside [0, inf)");
}
