#pragma once
/// \file
/// The fixed Cartesian mesh of the fracture plane (chapter 5, section 5.2.2): x along the length
/// from the wellbore, z in height, nx x nz equal rectangular cells of hx x hz. Cell index
/// c = i + nx k (x fastest). The fracture footprint lives on this mesh as a level set and as
/// cell lists (channel, tip, ribbon); the elasticity of (5.3) is the coplanar DDM operator of
/// the same grid. Re-meshing (PyFrac's domain doubling, Zia & Lecampion 2020) builds a new mesh
/// with the same cell counts and twice the extent about the same centre: coarsened().
/// Units: m.

#include <array>
#include <cmath>
#include <string>

#include "proppant/core/error.hpp"
#include "proppant/core/memory.hpp"
#include "proppant/core/types.hpp"

namespace proppant::fracture {

/// A rectangular nx x nz grid of cells covering [x_min, x_max] x [z_min, z_max].
class Mesh {
 public:
  /// Neighbour directions, in PyFrac's order (left, right, bottom, top).
  enum Side { left = 0, right = 1, bottom = 2, top = 3 };

  Mesh(Index nx, Index nz, double x_min, double x_max, double z_min, double z_max)
      : nx_(nx), nz_(nz), x_min_(x_min), z_min_(z_min) {
    require_in_range("fracture::Mesh", "nx", static_cast<double>(nx), 3, 1e5);
    require_in_range("fracture::Mesh", "nz", static_cast<double>(nz), 3, 1e5);
    require_finite("fracture::Mesh", "x_min", x_min);
    require_finite("fracture::Mesh", "z_min", z_min);
    require_positive("fracture::Mesh", "x_max - x_min", x_max - x_min);
    require_positive("fracture::Mesh", "z_max - z_min", z_max - z_min);
    // The elasticity embedding (2nx x 2nz spectra) and about twenty per-cell arrays dominate.
    require_memory("fracture::Mesh", std::to_string(nx) + " x " + std::to_string(nz) + " cells",
                   static_cast<double>(nx * nz) * (20 * 8 + 4 * 5 * 16 + 5 * 4 * 8));
    hx_ = (x_max - x_min) / static_cast<double>(nx);
    hz_ = (z_max - z_min) / static_cast<double>(nz);
  }

  /// A mesh given by its corner and cell sizes exactly (checkpoints restore meshes bit for bit).
  static Mesh from_cells(Index nx, Index nz, double x_min, double z_min, double hx, double hz) {
    require_positive("fracture::Mesh", "hx", hx);
    require_positive("fracture::Mesh", "hz", hz);
    Mesh m(nx, nz, x_min, x_min + hx * static_cast<double>(nx), z_min, z_min + hz * static_cast<double>(nz));
    m.hx_ = hx;
    m.hz_ = hz;
    return m;
  }

  /// A mesh centred on (x_centre, z_centre) with half-extents (half_x, half_z).
  static Mesh centred(Index nx, Index nz, double half_x, double half_z, double x_centre = 0.0,
                      double z_centre = 0.0) {
    require_positive("fracture::Mesh", "half_x", half_x);
    require_positive("fracture::Mesh", "half_z", half_z);
    return Mesh(nx, nz, x_centre - half_x, x_centre + half_x, z_centre - half_z, z_centre + half_z);
  }

  Index nx() const { return nx_; }
  Index nz() const { return nz_; }
  Index size() const { return nx_ * nz_; }
  double hx() const { return hx_; }  ///< cell size along x [m]
  double hz() const { return hz_; }  ///< cell size along z [m]
  double cell_area() const { return hx_ * hz_; }
  double diagonal() const { return std::sqrt(hx_ * hx_ + hz_ * hz_); }
  double x_min() const { return x_min_; }
  double z_min() const { return z_min_; }
  double x_max() const { return x_min_ + hx_ * static_cast<double>(nx_); }
  double z_max() const { return z_min_ + hz_ * static_cast<double>(nz_); }
  double x_centre() const { return x_min_ + 0.5 * hx_ * static_cast<double>(nx_); }
  double z_centre() const { return z_min_ + 0.5 * hz_ * static_cast<double>(nz_); }

  Index index(Index i, Index k) const { return i + nx_ * k; }
  Index column(Index c) const { return c % nx_; }
  Index row(Index c) const { return c / nx_; }
  double x(Index c) const { return x_min_ + (static_cast<double>(column(c)) + 0.5) * hx_; }
  double z(Index c) const { return z_min_ + (static_cast<double>(row(c)) + 0.5) * hz_; }

  /// The neighbour across a side, or -1 at the mesh boundary.
  Index neighbour(Index c, int side) const {
    const Index i = column(c), k = row(c);
    switch (side) {
      case left: return i > 0 ? c - 1 : -1;
      case right: return i + 1 < nx_ ? c + 1 : -1;
      case bottom: return k > 0 ? c - nx_ : -1;
      default: return k + 1 < nz_ ? c + nx_ : -1;
    }
  }
  std::array<Index, 4> neighbours(Index c) const {
    return {neighbour(c, left), neighbour(c, right), neighbour(c, bottom), neighbour(c, top)};
  }
  /// True for cells of the outer ring and the ring inside it: a front that reaches them calls for
  /// re-meshing (PyFrac's Frontlist is the second ring).
  bool near_boundary(Index c) const {
    const Index i = column(c), k = row(c);
    return i <= 1 || k <= 1 || i >= nx_ - 2 || k >= nz_ - 2;
  }

  /// The cell that contains (x, z), or -1 outside the mesh.
  Index locate(double x, double z) const {
    const double fi = std::floor((x - x_min_) / hx_), fk = std::floor((z - z_min_) / hz_);
    if (!(fi >= 0 && fk >= 0 && fi < static_cast<double>(nx_) && fk < static_cast<double>(nz_))) return -1;
    return index(static_cast<Index>(fi), static_cast<Index>(fk));
  }

  /// The doubled mesh: same nx, nz, twice the extent about the same centre (cells 2x larger).
  Mesh coarsened(double factor = 2.0) const {
    require_in_range("fracture::Mesh::coarsened", "factor", factor, 1.0, 16.0, Bound::open);
    return centred(nx_, nz_, factor * 0.5 * hx_ * static_cast<double>(nx_),
                   factor * 0.5 * hz_ * static_cast<double>(nz_), x_centre(), z_centre());
  }

  bool same_as(const Mesh& o) const {
    return nx_ == o.nx_ && nz_ == o.nz_ && hx_ == o.hx_ && hz_ == o.hz_ && x_min_ == o.x_min_ &&
           z_min_ == o.z_min_;
  }

 private:
  Index nx_, nz_;
  double x_min_, z_min_;
  double hx_ = 1, hz_ = 1;
};

}  // namespace proppant::fracture
