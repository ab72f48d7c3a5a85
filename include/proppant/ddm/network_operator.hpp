#pragma once
/// \file
/// The influence operator A of (7.7) for a mesh whose first nx ny elements form a uniform
/// coplanar grid (a planar hydraulic fracture) and whose remaining r elements are arbitrary
/// (natural fractures): the grid-grid block is applied by FFT (CoplanarOperator), the couplings
/// to and from the other elements are dense 3N x 3r and 3r x 3(nx ny) blocks. The product equals
/// the dense A to round-off at O(m log m + N r) cost and O(N r) memory instead of O(N^2).
/// Grid ordering: element i + nx j has centre c_0 + 2a i e1 + 2b j e2 in the frame of element 0.

#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/coplanar_operator.hpp"
#include "proppant/ddm/influence_matrix.hpp"
#include "proppant/ddm/rectangular_element.hpp"

namespace proppant::ddm {

class NetworkOperator {
 public:
  /// `nx` x `ny` leading elements form the grid (checked); the rest are coupled densely.
  NetworkOperator(const std::vector<RectangularElement>& elements, Index nx, Index ny,
                  const ElasticMedium& medium)
      : n_(static_cast<Index>(elements.size())), m_(nx * ny), grid_op_(make_grid(elements, nx, ny), medium) {
    check_element_layout(elements);
    const Index r = n_ - m_;
    rest_columns_.resize(3 * n_, 3 * r);
    rest_rows_.resize(3 * r, 3 * m_);
    for (Index j = 0; j < r; ++j)
      for (Index i = 0; i < n_; ++i)
        rest_columns_.block<3, 3>(3 * i, 3 * j) = influence_block(
            elements[static_cast<std::size_t>(i)], elements[static_cast<std::size_t>(m_ + j)], medium);
    for (Index j = 0; j < m_; ++j)
      for (Index i = 0; i < r; ++i)
        rest_rows_.block<3, 3>(3 * i, 3 * j) = influence_block(elements[static_cast<std::size_t>(m_ + i)],
                                                               elements[static_cast<std::size_t>(j)], medium);
  }

  Index size() const { return 3 * n_; }

  void apply(const VecX& x, VecX& y) const {
    VecX yg;
    grid_op_.apply(x.head(3 * m_), yg);
    y.resize(3 * n_);
    y.head(3 * m_) = yg;
    y.tail(3 * (n_ - m_)).noalias() = rest_rows_ * x.head(3 * m_);
    y.noalias() += rest_columns_ * x.tail(3 * (n_ - m_));
  }

  /// diag(A), for Jacobi preconditioning.
  VecX diagonal() const {
    VecX d(3 * n_);
    for (Index i = 0; i < m_; ++i) d.segment<3>(3 * i) = grid_op_.self_influence();
    for (Index k = 0; k < 3 * (n_ - m_); ++k) d[3 * m_ + k] = rest_columns_(3 * m_ + k, k);
    return d;
  }

 private:
  static CoplanarGrid make_grid(const std::vector<RectangularElement>& els, Index nx, Index ny) {
    require_in_range("NetworkOperator", "nx * ny", static_cast<double>(nx * ny), 1,
                     static_cast<double>(els.size()));
    const RectangularElement& e0 = els.front();
    const double a = e0.half_length(), b = e0.half_height();
    for (Index j = 0; j < ny; ++j) {
      for (Index i = 0; i < nx; ++i) {
        const RectangularElement& e = els[static_cast<std::size_t>(i + nx * j)];
        const Vec3 expect = e0.centre() + 2 * a * i * e0.frame().col(0) + 2 * b * j * e0.frame().col(1);
        const bool ok = (e.centre() - expect).norm() <= 1e-9 * (a + b) &&
                        (e.frame() - e0.frame()).cwiseAbs().maxCoeff() <= 1e-12 &&
                        std::abs(e.half_length() - a) <= 1e-12 * a &&
                        std::abs(e.half_height() - b) <= 1e-12 * b;
        if (!ok) {
          throw InvalidParameter("NetworkOperator: element " + std::to_string(i + nx * j) +
                                 " does not continue the uniform coplanar grid of element 0 (" +
                                 std::to_string(nx) + " x " + std::to_string(ny) + ")");
        }
      }
    }
    return CoplanarGrid{nx, ny, a, b};
  }

  Index n_, m_;
  CoplanarOperator grid_op_;
  MatX rest_columns_;  // A(:, rest)
  MatX rest_rows_;     // A(rest, grid)
};

}  // namespace proppant::ddm
