#pragma once
/// \file
/// Staggered (MAC, Harlow & Welch 1965) Cartesian grid: pressure at cell centres, velocity
/// component c on the faces normal to axis c. Uniform spacing per axis (anisotropic allowed).
///
/// Storage convention shared by every CFD field: a Field3 of (nx+1) x (ny+1) x (nz+1) values
/// with one ghost layer, so that cell (i,j,k) and the three faces on its low sides (i-1/2, j, k),
/// (i, j-1/2, k), (i, j, k-1/2) have the same linear index in every field. Face index i of the
/// x-velocity sits at x = x0 + i hx; cell i spans [x0 + i hx, x0 + (i+1) hx]. Units: m.

#include <array>

#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// Uniform staggered grid over the box [origin, origin + lengths].
class MacGrid {
 public:
  /// \param cells number of cells per axis, >= 1
  /// \param lengths box edge lengths [m], > 0
  /// \param origin low corner of the box [m]
  MacGrid(std::array<Index, 3> cells, Vec3 lengths, Vec3 origin = Vec3::Zero()) : n_(cells), origin_(origin) {
    static constexpr const char* names[3] = {"cells_x", "cells_y", "cells_z"};
    static constexpr const char* lnames[3] = {"length_x", "length_y", "length_z"};
    static constexpr const char* onames[3] = {"origin_x", "origin_y", "origin_z"};
    for (int a = 0; a < 3; ++a) {
      if (cells[a] < 1) throw_invalid("MacGrid", names[a], static_cast<double>(cells[a]), "[1, inf)");
      require_positive("MacGrid", lnames[a], lengths[a]);
      require_finite("MacGrid", onames[a], origin[a]);
      h_[a] = lengths[a] / static_cast<double>(cells[a]);
    }
    lengths_ = lengths;
  }

  Index cells(int axis) const { return n_[axis]; }
  const std::array<Index, 3>& cells() const { return n_; }
  Index cell_count() const { return n_[0] * n_[1] * n_[2]; }
  /// Spacing h_axis [m].
  double spacing(int axis) const { return h_[axis]; }
  double length(int axis) const { return lengths_[axis]; }
  const Vec3& origin() const { return origin_; }

  /// Cell-centre position [m].
  Vec3 cell_centre(Index i, Index j, Index k) const {
    return origin_ + Vec3((i + 0.5) * h_[0], (j + 0.5) * h_[1], (k + 0.5) * h_[2]);
  }
  /// Position of the face carrying velocity component `component` with index (i, j, k) [m].
  Vec3 face_centre(int component, Index i, Index j, Index k) const {
    Vec3 x = cell_centre(i, j, k);
    x[component] -= 0.5 * h_[component];
    return x;
  }

  /// A field in the shared staggered layout (see the file comment), filled with `init`.
  Field3<double> make_field(double init = 0.0) const {
    return Field3<double>(n_[0] + 1, n_[1] + 1, n_[2] + 1, 1, init);
  }

 private:
  std::array<Index, 3> n_;
  std::array<double, 3> h_{};
  Vec3 lengths_;
  Vec3 origin_;
};

}  // namespace proppant::cfd
