#pragma once
/// \file
/// Elasticity of the planar fracture, (5.3): the net pressure p - sigma_hmin at every cell from the
/// widths of all cells, p_net = C w, with C the opening block of the coplanar DDM operator
/// (ddm/coplanar_operator.hpp) of the fracture mesh, applied by FFT in O(N log N).
///
/// (5.3) is Kossecka's integral with prefactor G / (4 pi (1 - nu)) = E' / (8 pi); its collocation on
/// piecewise-constant rectangles is the DD kernel sigma_33 <- D3 of chapter 7 with w = -D3, so that
/// C_ii = (E' / (8 pi)) 8 sqrt(hx^2 + hz^2) / (hx hz), i.e. sqrt(2) E' / (pi h) for square cells
/// (checked in tests/fracture/elasticity.test.cpp).
/// Units: E [Pa], w [m], p [Pa].
///
/// Partly filled cells. For a static footprint whose edge cuts cells, static_width() applies the
/// filling-fraction correction of the self-influence used by PyFrac for initial states
/// (fracture_initialization.py, Rider & Napier type): with F the cell's filling fraction,
/// r = max(F - 1/4, 0.1), C_ii <- C_ii (1 + (pi/4)(1 - r)/r). During propagation (ILSA) tip cells
/// carry the asymptotic width instead and their collocation equation is dropped (see ehl.hpp).

#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/solvers/conjugate_gradient.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/coplanar_operator.hpp"
#include "proppant/fracture/mesh.hpp"

namespace proppant::fracture {

/// p_net = C w on a fracture mesh (homogeneous isotropic rock).
class Elasticity {
 public:
  /// \param youngs_modulus E [Pa] > 0; \param poisson_ratio nu [-] in [0, 0.5)
  Elasticity(const Mesh& mesh, double youngs_modulus, double poisson_ratio)
      : mesh_(mesh),
        medium_(checked_shear_modulus(youngs_modulus, poisson_ratio), poisson_ratio),
        op_(ddm::CoplanarGrid{mesh.nx(), mesh.nz(), 0.5 * mesh.hx(), 0.5 * mesh.hz(),
                              Vec3(mesh.x_min(), mesh.z_min(), 0.0)},
            medium_) {}

  const Mesh& mesh() const { return mesh_; }
  double youngs_modulus() const { return medium_.youngs_modulus(); }
  double poisson_ratio() const { return medium_.poisson_ratio(); }
  /// E' = E / (1 - nu^2) [Pa].
  double plane_strain_modulus() const { return medium_.plane_strain_modulus(); }

  /// p = C w on every cell; w holds zero outside the fracture.
  void apply(const VecX& w, VecX& p) const { op_.apply_opening(w, p); }
  void apply(const VecX& w, VecX& p, ddm::CoplanarOperator::Workspace& ws) const {
    op_.apply_opening(w, p, ws);
  }
  /// C entry for a receiver (dx, dz) cells from the source [Pa/m].
  double entry(Index dx, Index dz) const { return op_.opening_entry(dx, dz); }
  /// C_ii [Pa/m].
  double self() const { return op_.self_influence()[2]; }
  const ddm::CoplanarOperator& coplanar_operator() const { return op_; }

 private:
  static double checked_shear_modulus(double E, double nu) {
    require_positive("fracture::Elasticity", "youngs_modulus", E);
    require_in_range("fracture::Elasticity", "poisson_ratio", nu, 0.0, 0.5, Bound::closed, Bound::open);
    return E / (2.0 * (1.0 + nu));
  }
  Mesh mesh_;
  ddm::ElasticMedium medium_;
  ddm::CoplanarOperator op_;
};

/// The self-influence factor of a partly filled cell: 1 + (pi/4)(1 - r)/r, r = max(F - 1/4, 0.1).
inline double filling_fraction_correction(double fill) {
  const double r = std::max(fill - 0.25, 0.1);
  return 1.0 + 0.25 * pi * (1.0 - r) / r;
}

/// Widths of a static fracture with net pressure p_net on the active cells: solves
/// (C + diag((f(F_i) - 1) C_ii)) w = p_net on the active set (w = 0 elsewhere) by conjugate
/// gradients. `fill` holds each cell's filling fraction: 1 in fully open (channel) cells, which are
/// not corrected, and in (0, 1) in the cells the front cuts.
inline VecX static_width(const Elasticity& el, const std::vector<char>& active, const VecX& fill,
                         const VecX& p_net, const CgParams& params = {1e-12, 5000}) {
  const Index n = el.mesh().size();
  if (static_cast<Index>(active.size()) != n || fill.size() != n || p_net.size() != n) {
    throw InvalidParameter("fracture::static_width: active, fill and p_net must have one entry per cell (" +
                           std::to_string(n) + ")");
  }
  VecX extra = VecX::Zero(n);
  for (Index c = 0; c < n; ++c) {
    if (!active[static_cast<std::size_t>(c)]) continue;
    require_in_range("fracture::static_width", "fill", fill[c], 0.0, 1.0, Bound::open, Bound::closed);
    // Only cells cut by the front are corrected; a cell whose fill is 1 is a channel cell.
    if (fill[c] < 1.0) extra[c] = (filling_fraction_correction(fill[c]) - 1.0) * el.self();
  }
  struct Op {
    const Elasticity* el;
    const std::vector<char>* active;
    const VecX* extra;
    Index size() const { return el->mesh().size(); }
    void apply(const VecX& x, VecX& y) const {
      VecX m = x;
      for (Index k = 0; k < m.size(); ++k)
        if (!(*active)[static_cast<std::size_t>(k)]) m[k] = 0.0;
      el->apply(m, y);
      for (Index k = 0; k < m.size(); ++k)
        y[k] = (*active)[static_cast<std::size_t>(k)] ? y[k] + (*extra)[k] * m[k] : x[k];
    }
  } op{&el, &active, &extra};
  VecX rhs = p_net, diag(n);
  for (Index k = 0; k < n; ++k) diag[k] = el.self() + extra[k];
  mask_rhs_and_diagonal(active, rhs, diag);
  VecX w;
  const CgResult r = conjugate_gradient(op, rhs, w, params, JacobiPreconditioner(diag));
  require_converged("fracture::static_width", r, params);
  zero_fixed(active, w);
  return w;
}

}  // namespace proppant::fracture
