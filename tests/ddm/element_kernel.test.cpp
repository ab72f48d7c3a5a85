// Element kernel of the 3D DDM: the rectangle potential (7.3)-(7.4), its derivatives and the
// stresses (7.2) / displacements for D1, D2, D3, checked against independent quadrature.
#include <catch2/catch.hpp>

#include <cmath>

#include "point_dd_reference.hpp"
#include "proppant/core/rng.hpp"
#include "proppant/ddm/coplanar_operator.hpp"
#include "proppant/ddm/element_kernel.hpp"
#include "proppant/ddm/influence_matrix.hpp"

using namespace proppant;
using namespace proppant::ddm;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const ElasticMedium rock(1.06e10, 0.25);
constexpr double a = 1.0, b = 0.6;

double quadrature_of_potential(const Vec3& x) {  // (7.3) by 20x20 panels of 20-point Gauss
  std::vector<double> gx, gw;
  proppant_test::gauss_legendre(20, gx, gw);
  const int P = 20;
  double s = 0;
  for (int i = 0; i < P; ++i)
    for (int j = 0; j < P; ++j)
      for (int k = 0; k < 20; ++k)
        for (int l = 0; l < 20; ++l) {
          const double x1 = -a + (2 * i + 1 + gx[k]) * a / P, x2 = -b + (2 * j + 1 + gx[l]) * b / P;
          s += gw[k] * gw[l] * (a / P) * (b / P) / (x - Vec3(x1, x2, 0)).norm();
        }
  return s;
}
}  // namespace

TEST_CASE("The rectangle potential (7.4) equals the quadrature of (7.3) and its derivatives are consistent",
          "[ddm][kernel]") {
  // (7.4) against direct quadrature of (7.3): the point is off the element (x3 != 0), the
  // integrand is smooth and 400 Gauss panels converge to ~1e-13.
  for (const Vec3& x : {Vec3(0.7, -1.3, 0.45), Vec3(0.2, 0.1, -0.3), Vec3(-2.5, 1.5, 1.0)}) {
    CHECK_THAT(ddm::detail::rectangle_potential(x[0], x[1], x[2], a, b),
               WithinRel(quadrature_of_potential(x), 1e-10));
  }
  // Every derivative against a central difference of the next lower one (h = 1e-5, error
  // O(h^2 * fourth derivative) ~ 1e-9 relative at these distances).
  const Vec3 x(0.7, -1.3, 0.45);
  const double h = 1e-5;
  auto D = [&](const Vec3& p) {
    return ddm::detail::rectangle_potential_derivatives(p[0], p[1], p[2], a, b);
  };
  auto I = [&](const Vec3& p) { return ddm::detail::rectangle_potential(p[0], p[1], p[2], a, b); };
  const auto d = D(x);
  const Vec3 e1 = h * Vec3::UnitX(), e2 = h * Vec3::UnitY(), e3 = h * Vec3::UnitZ();
  auto fd = [&](auto f, const Vec3& e) { return (f(x + e) - f(x - e)) / (2 * h); };
  CHECK_THAT(d.I1, WithinRel(fd(I, e1), 1e-8));
  CHECK_THAT(d.I2, WithinRel(fd(I, e2), 1e-8));
  CHECK_THAT(d.I3, WithinRel(fd(I, e3), 1e-8));
  CHECK_THAT(d.I11, WithinRel(fd([&](const Vec3& p) { return D(p).I1; }, e1), 1e-7));
  CHECK_THAT(d.I22, WithinRel(fd([&](const Vec3& p) { return D(p).I2; }, e2), 1e-7));
  CHECK_THAT(d.I33, WithinRel(fd([&](const Vec3& p) { return D(p).I3; }, e3), 1e-7));
  CHECK_THAT(d.I12, WithinRel(fd([&](const Vec3& p) { return D(p).I1; }, e2), 1e-7));
  CHECK_THAT(d.I13, WithinRel(fd([&](const Vec3& p) { return D(p).I1; }, e3), 1e-7));
  CHECK_THAT(d.I23, WithinRel(fd([&](const Vec3& p) { return D(p).I2; }, e3), 1e-7));
  CHECK_THAT(d.I111, WithinRel(fd([&](const Vec3& p) { return D(p).I11; }, e1), 1e-6));
  CHECK_THAT(d.I112, WithinRel(fd([&](const Vec3& p) { return D(p).I11; }, e2), 1e-6));
  CHECK_THAT(d.I113, WithinRel(fd([&](const Vec3& p) { return D(p).I11; }, e3), 1e-6));
  CHECK_THAT(d.I122, WithinRel(fd([&](const Vec3& p) { return D(p).I22; }, e1), 1e-6));
  CHECK_THAT(d.I123, WithinRel(fd([&](const Vec3& p) { return D(p).I12; }, e3), 1e-6));
  CHECK_THAT(d.I133, WithinRel(fd([&](const Vec3& p) { return D(p).I33; }, e1), 1e-6));
  CHECK_THAT(d.I222, WithinRel(fd([&](const Vec3& p) { return D(p).I22; }, e2), 1e-6));
  CHECK_THAT(d.I223, WithinRel(fd([&](const Vec3& p) { return D(p).I22; }, e3), 1e-6));
  CHECK_THAT(d.I233, WithinRel(fd([&](const Vec3& p) { return D(p).I33; }, e2), 1e-6));
  CHECK_THAT(d.I333, WithinRel(fd([&](const Vec3& p) { return D(p).I33; }, e3), 1e-6));
}

TEST_CASE("Element stresses (7.2) and displacements for D1, D2, D3 match the integrated point-DD kernel",
          "[ddm][kernel][verification]") {
  // Reference: Kelvin + Volterra point kernel (tests/ddm/point_dd_reference.hpp), 16x16 panels
  // of 16-point Gauss; at these distances (>= 0.2 from the element) quadrature error < 1e-12.
  const proppant_test::PointKernel pk{rock.shear_modulus(), rock.poisson_ratio()};
  for (const Vec3& x : {Vec3(0.3, 0.2, 0.5), Vec3(1.7, -0.4, -0.3), Vec3(-2.5, 1.5, 1.0),
                        Vec3(0.2, 0.1, -0.2), Vec3(1.0, 0.6, 0.25), Vec3(-0.9, -3.0, 0.4)}) {
    for (int c = 0; c < 3; ++c) {
      Vec3 D = Vec3::Zero();
      D[c] = 1e-3;
      Vec3 u_ref;
      Mat3 s_ref;
      proppant_test::integrate(pk, x, a, b, D, 16, 16, u_ref, s_ref);
      const Mat3 s = element_stress(x, a, b, D, rock);
      const Vec3 u = element_displacement(x, a, b, D, rock);
      INFO("point (" << x.transpose() << "), component D" << c + 1);
      CHECK((s - s_ref).norm() <= 1e-9 * s_ref.norm());
      CHECK((u - u_ref).norm() <= 1e-9 * u_ref.norm());
    }
  }
}

TEST_CASE("Across the element the displacement jumps by D (7.1) and the tractions are continuous",
          "[ddm][kernel]") {
  // (7.1): D = u(0-) - u(0+). Inside the element the jump is exact (solid angle 2 pi).
  const Vec3 D(0.3e-3, -0.2e-3, 1e-3);
  for (const Vec3& p : {Vec3(0.1, 0.1, 0.0), Vec3(-0.8, 0.5, 0.0)}) {
    const Vec3 jump =
        element_displacement(p, a, b, D, rock, -1.0) - element_displacement(p, a, b, D, rock, +1.0);
    CHECK((jump - D).norm() <= 1e-14);
  }
  // Off the element on its plane (beyond the edges, on the edge extensions) there is no jump.
  for (const Vec3& p : {Vec3(1.5, 0.2, 0.0), Vec3(1.0, -1.8, 0.0), Vec3(3.0, 0.6, 0.0)}) {
    const Vec3 jump =
        element_displacement(p, a, b, D, rock, -1.0) - element_displacement(p, a, b, D, rock, +1.0);
    CHECK(jump.norm() <= 1e-14);
  }
  // Traction (s13, s23, s33) on the plane equals its limit from either side (checked at
  // x3 = +-1e-7: the difference is O(x3) ~ 1e-7 relative), including points on the
  // extension of the edges (x1 = a, x2 = b), where the corner forms need the reflections.
  for (const Vec3& p : {Vec3(0.0, 0.0, 0.0), Vec3(0.4, -0.3, 0.0), Vec3(2.0, 0.0, 0.0), Vec3(1.0, -1.8, 0.0),
                        Vec3(-3.0, 0.6, 0.0), Vec3(2.0, 2.0, 0.0)}) {
    const Mat3 s0 = element_stress(p, a, b, D, rock);
    for (double z : {1e-7, -1e-7}) {
      const Mat3 sz = element_stress(p + Vec3(0, 0, z), a, b, D, rock);
      INFO("point (" << p.transpose() << ") z = " << z);
      CHECK(std::isfinite(s0.norm()));
      CHECK((s0.col(2) - sz.col(2)).norm() <= 1e-5 * s0.col(2).norm());
    }
  }
}

TEST_CASE("The far field of an element decays as 1/r^3", "[ddm][kernel]") {
  // A DD element is a force-dipole (moment) source: stresses ~ M / r^3 (Kelvin dipole). From
  // R = 100 a to 200 a the ratio is 1/8 up to O((a/R)^2) = 1e-4 corrections.
  const Vec3 dir = Vec3(0.3, -0.5, 0.8).normalized();
  for (int c = 0; c < 3; ++c) {
    Vec3 D = Vec3::Zero();
    D[c] = 1.0;
    const double s1 = element_stress(Vec3(100.0 * dir), a, b, D, rock).norm();
    const double s2 = element_stress(Vec3(200.0 * dir), a, b, D, rock).norm();
    CHECK_THAT(s2 / s1, WithinRel(0.125, 1e-3));
  }
}

TEST_CASE("Equal coplanar elements influence each other reciprocally and the on-plane kernel equals (7.2)",
          "[ddm][kernel][influence]") {
  // Betti reciprocity for equal-area elements: A_ij = A_ji^T in the shared frame.
  CoplanarGrid g{5, 4, 0.7, 0.45};
  const auto els = g.elements();
  const MatX A = assemble_influence_matrix(els, rock);
  CHECK((A - A.transpose()).norm() <= 1e-12 * A.norm());
  // The fast on-plane path of the assembly equals the general kernel (7.2).
  for (const Index j : {0, 7, 19}) {
    for (const Index i : {3, 11, 18}) {
      const Mat3 general = influence_block(els[i], els[j], rock);
      CHECK((A.block<3, 3>(3 * i, 3 * j) - general).norm() <= 1e-12 * general.norm());
    }
  }
}

TEST_CASE("FFT and dense coplanar products agree to round-off for all three components",
          "[ddm][coplanar][fft]") {
  CoplanarGrid g{9, 7, 0.8, 0.5};
  const CoplanarOperator op(g, rock);
  const MatX A = assemble_influence_matrix(g.elements(), rock);
  Rng rng(7);
  VecX D(A.cols());
  for (Index k = 0; k < D.size(); ++k) D[k] = rng.uniform(-1.0, 1.0);
  VecX t_fft;
  op.apply(D, t_fft);
  const VecX t_dense = A * D;
  CHECK((t_fft - t_dense).norm() <= 1e-13 * t_dense.norm());
  CHECK_THAT(op.self_influence()[2], WithinRel(A(2, 2), 1e-14));
}

TEST_CASE("Bad element and medium input is rejected with the component, parameter and range",
          "[ddm][errors]") {
  CHECK_THROWS_WITH(ElasticMedium(1e10, 0.5), "ElasticMedium: poisson_ratio = 0.5 is outside (-1, 0.5)");
  CHECK_THROWS_WITH(ElasticMedium(0.0, 0.25), "ElasticMedium: shear_modulus = 0 is outside (0, inf)");
  CHECK_THROWS_WITH(RectangularElement::make(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), -1.0, 1.0),
                    "RectangularElement: half_length = -1 is outside (0, inf)");
  CHECK_THROWS_AS(RectangularElement::make(Vec3::Zero(), Vec3::UnitX(), Vec3(1, 1, 0), 1.0, 1.0),
                  InvalidParameter);
  // Overlapping elements: a collocation point on another element.
  std::vector<RectangularElement> els{
      RectangularElement::make(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), 1.0, 1.0),
      RectangularElement::make(Vec3(0.5, 0, 0), Vec3::UnitX(), Vec3::UnitZ(), 1.0, 1.0)};
  CHECK_THROWS_WITH(assemble_influence_matrix(els, rock),
                    Catch::Contains("the centre of element 0 lies on element 1"));
  CHECK_THROWS_WITH((CoplanarGrid{0, 3, 1.0, 1.0}.elements()), "CoplanarGrid: nx = 0 is outside [1, 1e+07]");
}
