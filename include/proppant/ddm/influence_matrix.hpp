#pragma once
/// \file
/// Influence assembly: the 3N x 3N matrix A of (7.7) relating the displacement discontinuities
/// of N rectangular elements to the tractions they induce at every element's collocation point
/// (its centre), each in the receiving element's own frame.
///
///   t_i = sum_j A_ij D_j,   t_i = (sigma_13, sigma_23, sigma_33) on element i (shear along e1,
///   shear along e2, normal; tension positive), D_j = (D1, D2, D3) of element j in j's frame.
///
/// A_ij = T sigma^(j)(x_i) n, with sigma^(j) the stresses (7.2) of element j in its frame for unit
/// D_k, T = E_i^T E_j the frame rotation and n = T^T e3 the receiver normal in j's frame.
/// Row 3i + m is traction component m of element i; column 3j + k is D_k of element j.
/// Units: A [Pa/m]. Validity: a collocation point must not lie on another element (checked).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/element_kernel.hpp"
#include "proppant/ddm/rectangular_element.hpp"

namespace proppant::ddm {

/// 3x3 block of A: traction on `receiver` (its frame) per unit D of `source` (its frame).
inline Mat3 influence_block(const RectangularElement& receiver, const RectangularElement& source,
                            const ElasticMedium& medium) {
  const Mat3 T = receiver.frame().transpose() * source.frame();
  const Vec3 n = T.transpose().col(2);  // receiver normal in the source frame
  const Vec3 x = source.to_local(receiver.centre());
  const UnitStresses s = element_unit_stresses(x, source.half_length(), source.half_height(), medium);
  Mat3 block;
  for (int k = 0; k < 3; ++k) block.col(k) = T * (s[k] * n);
  return block;
}

namespace detail {
/// Whether two elements in one plane overlap with a positive area (separating-axis test in the
/// plane; sharing an edge or a corner is not an overlap).
inline bool coplanar_interiors_overlap(const RectangularElement& p, const RectangularElement& s, double tol) {
  const Mat3 T = s.frame().transpose() * p.frame();  // p's axes in s's frame
  const Vec3 c = s.to_local(p.centre());
  const Vec3 axes[4] = {Vec3::UnitX(), Vec3::UnitY(), T.col(0), T.col(1)};
  for (const Vec3& ax : axes) {
    const double rs = s.half_length() * std::abs(ax[0]) + s.half_height() * std::abs(ax[1]);
    const double rp =
        p.half_length() * std::abs(ax.dot(T.col(0))) + p.half_height() * std::abs(ax.dot(T.col(1)));
    if (std::abs(ax.dot(c)) >= rs + rp - tol) return false;
  }
  return true;
}
}  // namespace detail

/// Throw InvalidParameter if a collocation point lies on (or on the edge of) another element,
/// where the influence is singular (intersecting elements), or if two elements in one plane
/// overlap (partly or wholly: the same crack counted twice).
inline void check_element_layout(const std::vector<RectangularElement>& elements) {
  const Index n = static_cast<Index>(elements.size());
  if (n == 0) throw InvalidParameter("ddm mesh: number of elements = 0 is outside [1, inf)");
  for (Index i = 0; i < n; ++i) {
    for (Index j = 0; j < n; ++j) {
      if (i == j) continue;
      const auto& s = elements[static_cast<std::size_t>(j)];
      const auto& r = elements[static_cast<std::size_t>(i)];
      const Vec3 x = s.to_local(r.centre());
      const double tol = 1e-9 * std::min(s.half_length(), s.half_height());
      const bool on_plane = std::abs(x[2]) <= tol;
      const bool inside = std::abs(x[0]) <= s.half_length() + tol && std::abs(x[1]) <= s.half_height() + tol;
      if (on_plane && inside) {
        throw InvalidParameter("ddm mesh: the centre of element " + std::to_string(i) + " lies on element " +
                               std::to_string(j) +
                               " (overlapping or intersecting elements); valid meshes have every "
                               "element centre off all other elements");
      }
      const bool parallel = std::abs(std::abs(r.normal().dot(s.normal())) - 1.0) <= 1e-12;
      if (j > i && on_plane && parallel && detail::coplanar_interiors_overlap(r, s, tol)) {
        throw InvalidParameter("ddm mesh: elements " + std::to_string(i) + " and " + std::to_string(j) +
                               " lie in one plane and overlap; valid meshes have elements that meet at "
                               "most along edges");
      }
    }
  }
}

/// Dense influence matrix A (3N x 3N) of (7.7), written into `A` (resized; its storage is
/// reused when the size matches, which spares the page faults of a fresh 9N^2 allocation).
/// Validates the layout first. Pairs of elements with the same frame in the same plane take
/// the cheaper on-plane kernel (same values, see coplanar_unit_tractions).
inline void assemble_influence_matrix(const std::vector<RectangularElement>& elements,
                                      const ElasticMedium& medium, MatX& A) {
  check_element_layout(elements);
  const Index n = static_cast<Index>(elements.size());
  A.resize(3 * n, 3 * n);
  const Index ld = 3 * n;
  for (Index j = 0; j < n; ++j) {
    const RectangularElement& src = elements[static_cast<std::size_t>(j)];
    const double tol = 1e-12 * std::max(src.half_length(), src.half_height());
    double* c0 = A.data() + 3 * j * ld;  // columns 3j, 3j+1, 3j+2
    double* c1 = c0 + ld;
    double* c2 = c1 + ld;
    for (Index i = 0; i < n; ++i) {
      const RectangularElement& rec = elements[static_cast<std::size_t>(i)];
      const Vec3 x = src.to_local(rec.centre());
      const Index r = 3 * i;
      if (std::abs(x[2]) <= tol && (rec.frame() - src.frame()).cwiseAbs().maxCoeff() <= 1e-14) {
        const CoplanarTractions t =
            coplanar_unit_tractions(x[0], x[1], src.half_length(), src.half_height(), medium);
        c0[r] = t.s13_from_d1;
        c0[r + 1] = t.s13_from_d2;
        c0[r + 2] = 0.0;
        c1[r] = t.s13_from_d2;
        c1[r + 1] = t.s23_from_d2;
        c1[r + 2] = 0.0;
        c2[r] = 0.0;
        c2[r + 1] = 0.0;
        c2[r + 2] = t.normal_from_opening;
      } else {
        const Mat3 B = influence_block(rec, src, medium);
        for (int m = 0; m < 3; ++m) {
          c0[r + m] = B(m, 0);
          c1[r + m] = B(m, 1);
          c2[r + m] = B(m, 2);
        }
      }
    }
  }
}

/// Dense influence matrix A (3N x 3N) of (7.7), returned.
inline MatX assemble_influence_matrix(const std::vector<RectangularElement>& elements,
                                      const ElasticMedium& medium) {
  MatX A;
  assemble_influence_matrix(elements, medium, A);
  return A;
}

}  // namespace proppant::ddm
