#pragma once
/// \file
/// Stresses (7.2) and displacements induced by a rectangular displacement-discontinuity element
/// with uniform D = (D1, D2, D3), in the element's own frame.
///
/// Model: homogeneous, isotropic, linear elastic, infinite medium (Rongved 1957; Salamon 1964;
/// Crouch & Starfield 1983, ch. 9; Shou 1993). With f = I / (8 pi (1 - nu)), I the rectangle
/// potential (7.3)-(7.4) and its derivatives I_ij, I_ijk (see detail/rectangle_potential.hpp):
///
///   u1 = (2(1-nu) f3 - x3 f11) D1 - x3 f12 D2 - ((1-2nu) f1 + x3 f13) D3
///   u2 = -x3 f12 D1 + (2(1-nu) f3 - x3 f22) D2 - ((1-2nu) f2 + x3 f23) D3
///   u3 = ((1-2nu) f1 - x3 f13) D1 + ((1-2nu) f2 - x3 f23) D2 + (2(1-nu) f3 - x3 f33) D3
///
/// and Hooke's law gives (7.2), sigma = 2 G (...) f-terms = G / (4 pi (1 - nu)) (...) I-terms:
///   s11 = [2 I13 - x3 I111] D1 + [2nu I23 - x3 I112] D2 + [I33 + (1-2nu) I22 - x3 I113] D3
///   s22 = [2nu I13 - x3 I122] D1 + [2 I23 - x3 I222] D2 + [I33 + (1-2nu) I11 - x3 I223] D3
///   s33 = [-x3 I133] D1 + [-x3 I233] D2 + [I33 - x3 I333] D3
///   s12 = [(1-nu) I23 - x3 I112] D1 + [(1-nu) I13 - x3 I122] D2 + [-(1-2nu) I12 - x3 I123] D3
///   s13 = [I33 + nu I22 - x3 I113] D1 + [-nu I12 - x3 I123] D2 + [-x3 I133] D3
///   s23 = [-nu I12 - x3 I123] D1 + [I33 + nu I11 - x3 I223] D2 + [-x3 I233] D3
/// (re-derived here from the displacements; it agrees with the printed (7.2) term by term, see
/// docs/ddm.md). Sign convention (7.1): D = u(0-) - u(0+); opening is D3 < 0; tension positive.
/// The jump of u across the element is u(0-) - u(0+) = D (from I3 -> -2 pi sign(x3)).
/// Validity: everywhere except on the element's edges (the stresses are singular there); on the
/// plane x3 = 0 the stresses are continuous, the displacements take the side `side` (+1: 0+).
/// Units: G [Pa], D [m], x [m] -> stress [Pa], displacement [m].

#include <array>

#include "proppant/core/types.hpp"
#include "proppant/ddm/detail/rectangle_potential.hpp"
#include "proppant/ddm/elastic_medium.hpp"
#include "proppant/ddm/rectangular_element.hpp"

namespace proppant::ddm {

/// Stress tensors in the element frame for unit D1, D2, D3 (index 0, 1, 2) [Pa/m].
using UnitStresses = std::array<Mat3, 3>;

/// Stresses at local point x (element frame) for unit D1, D2, D3 of a rectangle a x b.
inline UnitStresses element_unit_stresses(const Vec3& x, double a, double b, const ElasticMedium& medium) {
  const auto d = detail::rectangle_potential_derivatives<detail::StressDerivatives>(x[0], x[1], x[2], a, b);
  const double nu = medium.poisson_ratio();
  const double c = medium.shear_modulus() / (4.0 * pi * (1.0 - nu));
  const double x3 = x[2];
  UnitStresses s;
  auto fill = [c](Mat3& m, double s11, double s22, double s33, double s12, double s13, double s23) {
    m << s11, s12, s13, s12, s22, s23, s13, s23, s33;
    m *= c;
  };
  fill(s[0], 2 * d.I13 - x3 * d.I111, 2 * nu * d.I13 - x3 * d.I122, -x3 * d.I133,
       (1 - nu) * d.I23 - x3 * d.I112, d.I33 + nu * d.I22 - x3 * d.I113, -nu * d.I12 - x3 * d.I123);
  fill(s[1], 2 * nu * d.I23 - x3 * d.I112, 2 * d.I23 - x3 * d.I222, -x3 * d.I233,
       (1 - nu) * d.I13 - x3 * d.I122, -nu * d.I12 - x3 * d.I123, d.I33 + nu * d.I11 - x3 * d.I223);
  fill(s[2], d.I33 + (1 - 2 * nu) * d.I22 - x3 * d.I113, d.I33 + (1 - 2 * nu) * d.I11 - x3 * d.I223,
       d.I33 - x3 * d.I333, -(1 - 2 * nu) * d.I12 - x3 * d.I123, -x3 * d.I133, -x3 * d.I233);
  return s;
}

/// Tractions on the element's own plane (x3 = 0), per unit D, for a receiver with the same
/// frame: the only non-zero couplings are sigma_13, sigma_23 <- D1, D2 and sigma_33 <- D3.
/// Cheaper than element_unit_stresses (no third derivatives); used for coplanar pairs.
struct CoplanarTractions {
  double normal_from_opening = 0;  ///< sigma_33 per unit D3 [Pa/m]
  double s13_from_d1 = 0;          ///< sigma_13 per unit D1 [Pa/m]
  double s13_from_d2 = 0;          ///< sigma_13 per unit D2 (= sigma_23 per unit D1) [Pa/m]
  double s23_from_d2 = 0;          ///< sigma_23 per unit D2 [Pa/m]
};

inline CoplanarTractions coplanar_unit_tractions(double x1, double x2, double a, double b,
                                                 const ElasticMedium& medium) {
  const double s1 = x1 < 0 ? -1.0 : 1.0, s2 = x2 < 0 ? -1.0 : 1.0;
  x1 = std::abs(x1);
  x2 = std::abs(x2);
  double I11 = 0, I22 = 0, I12 = 0;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const double s = (i == j) ? 1.0 : -1.0;
      const double X = x1 - (i == 0 ? a : -a), Y = x2 - (j == 0 ? b : -b);
      const double r = std::sqrt(X * X + Y * Y), ir = 1.0 / r;
      const double P = Y >= 0 ? 1.0 / (r + Y) : (r - Y) / (X * X);
      const double Q = X >= 0 ? 1.0 / (r + X) : (r - X) / (Y * Y);
      if (X != 0.0) I11 += s * X * P * ir;
      if (Y != 0.0) I22 += s * Y * Q * ir;
      I12 += s * ir;
    }
  }
  I12 *= s1 * s2;
  const double nu = medium.poisson_ratio();
  const double c = medium.shear_modulus() / (4.0 * pi * (1.0 - nu));
  CoplanarTractions t;
  t.normal_from_opening = -c * (I11 + I22);
  t.s13_from_d1 = -c * (I11 + (1 - nu) * I22);
  t.s13_from_d2 = -c * nu * I12;
  t.s23_from_d2 = -c * ((1 - nu) * I11 + I22);
  return t;
}

/// Stress tensor (element frame) at local point x for DD vector D (element frame) [Pa].
inline Mat3 element_stress(const Vec3& x, double a, double b, const Vec3& D, const ElasticMedium& medium) {
  const UnitStresses s = element_unit_stresses(x, a, b, medium);
  return s[0] * D[0] + s[1] * D[1] + s[2] * D[2];
}

/// Displacement (element frame) at local point x for DD vector D (element frame) [m].
/// On the element plane the limit from side `side` (+1: x3 -> 0+, -1: x3 -> 0-) is taken.
inline Vec3 element_displacement(const Vec3& x, double a, double b, const Vec3& D,
                                 const ElasticMedium& medium, double side = 1.0) {
  const auto d = detail::rectangle_potential_derivatives(x[0], x[1], x[2], a, b, side);
  const double nu = medium.poisson_ratio();
  const double c = 1.0 / (8.0 * pi * (1.0 - nu));
  const double x3 = x[2], c1 = 2 * (1 - nu), c2 = 1 - 2 * nu;
  Vec3 u;
  u[0] = (c1 * d.I3 - x3 * d.I11) * D[0] - x3 * d.I12 * D[1] - (c2 * d.I1 + x3 * d.I13) * D[2];
  u[1] = -x3 * d.I12 * D[0] + (c1 * d.I3 - x3 * d.I22) * D[1] - (c2 * d.I2 + x3 * d.I23) * D[2];
  u[2] = (c2 * d.I1 - x3 * d.I13) * D[0] + (c2 * d.I2 - x3 * d.I23) * D[1] + (c1 * d.I3 - x3 * d.I33) * D[2];
  return c * u;
}

/// Element-level convenience: global point, element and D in the element frame; result in the
/// element frame.
inline Mat3 element_stress(const RectangularElement& e, const Vec3& global_point, const Vec3& D,
                           const ElasticMedium& medium) {
  return element_stress(e.to_local(global_point), e.half_length(), e.half_height(), D, medium);
}
}  // namespace proppant::ddm
