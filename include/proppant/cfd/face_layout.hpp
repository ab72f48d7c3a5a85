#pragma once
/// \file
/// The "algebra" of the flow engine (in Boost.Odeint's sense: the loops, not the arithmetic):
/// which velocity faces are unknowns, which cells are solid, which axes are trivial, and the
/// loops over faces, unknowns, cells and ghost planes that every stage of the step uses.
///
/// Face flags (one per stored face of each velocity component, shared MAC layout of
/// mac_grid.hpp):
///   - active:   a fluid unknown;
///   - fixed:    a prescribed value (wall, inflow, or a face touching a solid cell);
///   - solid_in: inside a solid (both neighbouring cells solid): u = 0, mirrored in the
///               tangential viscous fluxes so that a wall on a cell face sits half-way;
///   - outflow:  normal face of an open (pressure) boundary: extrapolated by the predictor and
///               set by the projection.
/// A periodic axis with one cell is trivial: every field is uniform along it, so the stencils use
/// a zero offset there (no derivative, no ghost traffic: 2D runs cost 2D work).

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// The three velocity components, each on its own faces (shared layout of mac_grid.hpp).
using VelocityField = std::array<Field3<double>, 3>;

/// Values of the face flags (see the file comment).
struct FaceFlag {
  static constexpr std::uint8_t active = 0;
  static constexpr std::uint8_t fixed = 1;
  static constexpr std::uint8_t solid_in = 2;
  static constexpr std::uint8_t outflow = 3;
};

/// Face flags, solid cells, trivial axes and the loops over them, for one grid, box and mask.
class FaceLayout {
 public:
  FaceLayout() = default;

  /// Throws InvalidParameter when the mask leaves no fluid cell.
  FaceLayout(const MacGrid& grid, const BoxBoundary& bc, const SolidMask& mask) {
    masked_ = mask.fluid_cells() >= 0 && mask.any();
    for (int a = 0; a < 3; ++a) {
      n_[a] = grid.cells(a);
      periodic_[a] = bc.periodic(a);
      for (int s = 0; s < 2; ++s) {
        pressure_[a][s] = bc.pressure_condition(a, s);
        neumann_tangential_[a][s] = bc.zero_gradient_tangential(a, s);
      }
    }
    for (int c = 0; c < 3; ++c)
      flag_[c] = Field3<std::uint8_t>(n_[0] + 1, n_[1] + 1, n_[2] + 1, 1, FaceFlag::fixed);
    for (int a = 0; a < 3; ++a) {
      stride_[a] = flag_[0].stride(a);
      trivial_[a] = periodic_[a] && n_[a] == 1;
      es_[a] = trivial_[a] ? 0 : stride_[a];
      h_[a] = grid.spacing(a);
      ih2_[a] = 1.0 / (h_[a] * h_[a]);
      if (!trivial_[a]) live_[static_cast<std::size_t>(nlive_++)] = a;
    }
    build(mask);
  }

  Index n(int a) const { return n_[a]; }
  bool periodic(int a) const { return periodic_[a]; }
  /// One periodic cell along a: nothing varies along it.
  bool trivial(int a) const { return trivial_[a]; }
  /// Pressure condition of face (axis a, side s).
  PressureCondition pressure_condition(int a, int s) const { return pressure_[a][s]; }
  /// An open (Outflow, ConstantPressure) face: Dirichlet pressure.
  bool open(int a, int s) const { return pressure_[a][s] == PressureCondition::dirichlet; }
  /// A face whose tangential velocity has zero gradient (open faces and VelocityOutlet): the
  /// ghost rule of ghosts.hpp, the spectral axis of the direct momentum solvers
  /// (momentum_solve.hpp) and what transported turbulence scalars see (zero gradient).
  bool zero_gradient_tangential(int a, int s) const { return neumann_tangential_[a][s]; }
  /// A VelocityOutlet face: prescribed normal velocity, zero-gradient tangential velocity.
  bool velocity_outlet(int a, int s) const { return neumann_tangential_[a][s] && !open(a, s); }
  /// Storage stride along a.
  Index stride(int a) const { return stride_[a]; }
  /// Stencil offset along a (0 along a trivial axis).
  Index offset(int a) const { return es_[a]; }
  double h(int a) const { return h_[a]; }
  double ih2(int a) const { return ih2_[a]; }
  /// The non-trivial axes, the only ones stencils visit: live(0 .. nlive()-1).
  int live(int i) const { return live_[static_cast<std::size_t>(i)]; }
  int nlive() const { return nlive_; }
  /// Smallest spacing over the non-trivial axes [m] (all axes when every axis is trivial).
  double h_min() const {
    double m = 0.0;
    for (int i = 0; i < nlive_; ++i) m = (i == 0 || h_[live(i)] < m) ? h_[live(i)] : m;
    return nlive_ > 0 ? m : std::min({h_[0], h_[1], h_[2]});
  }

  bool masked() const { return masked_; }
  std::uint8_t flag(int c, Index q) const { return flag_[c][q]; }
  /// Whether face q of component c is fixed by the solid mask (touches a solid cell), as opposed
  /// to a box-face boundary value: the faces that carry the solid's velocity.
  bool solid_face(int c, Index q) const {
    return masked_ && solid_face_[c][static_cast<std::size_t>(q)] != 0;
  }
  /// Re-flag the faces for a new solid mask (same grid and box); bumps mask_version().
  void set_mask(const SolidMask& mask) {
    masked_ = mask.fluid_cells() >= 0 && mask.any();
    build(mask);
    ++mask_version_;
  }
  /// Incremented by every set_mask() (lets derived data know when to refresh).
  long mask_version() const { return mask_version_; }
  bool is_solid(Index q) const { return masked_ && cell_solid_[static_cast<std::size_t>(q)] != 0; }
  Index fluid_cells() const { return fluid_cell_count_; }

  Index linear(Index i, Index j, Index k) const { return flag_[0].linear(i, j, k); }
  Index storage_size() const { return flag_[0].storage_size(); }

  /// The stored faces of component c: along c indices [0, n_c] (periodic: [0, n_c)), along the
  /// others [0, n_a); with include_dup, periodic duplicates are visited too. f(i, j, k, q).
  template <class F>
  void for_faces(int c, bool include_dup, F&& f) const {
    std::array<Index, 3> hi{n_[0], n_[1], n_[2]};
    if (!periodic_[c] || include_dup) hi[c] += 1;
    for (Index k = 0; k < hi[2]; ++k)
      for (Index j = 0; j < hi[1]; ++j)
        for (Index i = 0; i < hi[0]; ++i) f(i, j, k, linear(i, j, k));
  }

  /// The fluid unknowns of component c (linear index). f(q).
  template <class F>
  void for_active(int c, F&& f) const {
    std::array<Index, 3> lo{0, 0, 0};
    std::array<Index, 3> hi{n_[0], n_[1], n_[2]};
    if (!periodic_[c]) lo[c] = 1;
    const auto& fl = flag_[c];
    for (Index k = lo[2]; k < hi[2]; ++k)
      for (Index j = lo[1]; j < hi[1]; ++j) {
        const Index row = linear(0, j, k);
        if (masked_) {
          for (Index i = lo[0]; i < hi[0]; ++i)
            if (fl[row + i] == FaceFlag::active) f(row + i);
        } else {
          for (Index i = lo[0]; i < hi[0]; ++i) f(row + i);
        }
      }
  }

  /// The cells, k outermost. f(i, j, k, q).
  template <class F>
  void for_cells(F&& f) const {
    for (Index k = 0; k < n_[2]; ++k)
      for (Index j = 0; j < n_[1]; ++j)
        for (Index i = 0; i < n_[0]; ++i) f(i, j, k, linear(i, j, k));
  }

  /// f(ghost_lo, ghost_hi, first, last) for every line along axis a (the other axes over their
  /// full stored range, ghosts included), with the linear indices of cells -1, n, 0, n-1.
  template <class F>
  void for_plane(int a, F&& f) const {
    const int b = (a + 1) % 3, d = (a + 2) % 3;
    for (Index jb = -1; jb <= n_[b] + 1; ++jb)
      for (Index jd = -1; jd <= n_[d] + 1; ++jd) {
        std::array<Index, 3> idx{};
        idx[b] = jb;
        idx[d] = jd;
        idx[a] = 0;
        const Index q0 = linear(idx[0], idx[1], idx[2]);
        const Index sa = stride_[a];
        f(q0 - sa, q0 + n_[a] * sa, q0, q0 + (n_[a] - 1) * sa);
      }
  }

 private:
  void build(const SolidMask& mask) {
    const std::size_t total = static_cast<std::size_t>(storage_size());
    cell_solid_.assign(total, 0);
    if (masked_) {
      for_cells([&](Index i, Index j, Index k, Index q) {
        cell_solid_[static_cast<std::size_t>(q)] = mask.solid(i, j, k) ? 1 : 0;
      });
      // Ghost cells: periodic wrap (walls count as fluid here; their faces are flagged below).
      for (int a = 0; a < 3; ++a) {
        if (!periodic_[a]) continue;
        for_plane(a, [&](Index q_ghost_lo, Index q_ghost_hi, Index q_first, Index q_last) {
          cell_solid_[static_cast<std::size_t>(q_ghost_lo)] = cell_solid_[static_cast<std::size_t>(q_last)];
          cell_solid_[static_cast<std::size_t>(q_ghost_hi)] = cell_solid_[static_cast<std::size_t>(q_first)];
        });
      }
    }
    fluid_cell_count_ = 0;
    for_cells([&](Index, Index, Index, Index q) { fluid_cell_count_ += is_solid(q) ? 0 : 1; });
    if (fluid_cell_count_ == 0)
      throw_invalid("IncompressibleFlow", "fluid cell count", 0.0, "[1, inf) (the mask leaves no fluid)");

    for (int c = 0; c < 3; ++c) {
      const Index sc = stride_[c];
      solid_face_[c].assign(masked_ ? total : 0, 0);
      for_faces(c, true, [&](Index i, Index j, Index k, Index q) {
        const std::array<Index, 3> idx{i, j, k};
        std::uint8_t fl = FaceFlag::active;
        const bool box_face = !periodic_[c] && (idx[c] == 0 || idx[c] == n_[c]);
        if (box_face) {
          fl = open(c, idx[c] == 0 ? 0 : 1) ? FaceFlag::outflow : FaceFlag::fixed;
        }
        if (masked_) {
          const bool s_hi =
              idx[c] < n_[c] || periodic_[c] ? cell_solid_[static_cast<std::size_t>(q)] != 0 : false;
          const bool s_lo =
              idx[c] > 0 || periodic_[c] ? cell_solid_[static_cast<std::size_t>(q - sc)] != 0 : false;
          if (s_hi && s_lo) {
            fl = FaceFlag::solid_in;
          } else if (s_hi || s_lo) {
            fl = FaceFlag::fixed;
          }
          if ((s_hi || s_lo) && !box_face) solid_face_[c][static_cast<std::size_t>(q)] = 1;
        }
        flag_[c][q] = fl;
      });
    }
  }

  std::array<Index, 3> n_{1, 1, 1};
  std::array<bool, 3> periodic_{};
  std::array<std::array<PressureCondition, 2>, 3> pressure_{};
  std::array<std::array<bool, 2>, 3> neumann_tangential_{};
  std::array<Field3<std::uint8_t>, 3> flag_;
  std::vector<std::uint8_t> cell_solid_;
  std::array<std::vector<std::uint8_t>, 3> solid_face_;  // 1: flagged by the mask
  Index fluid_cell_count_ = 0;
  bool masked_ = false;
  long mask_version_ = 0;
  std::array<Index, 3> stride_{};  // storage strides
  std::array<Index, 3> es_{};      // stencil offsets (0 along trivial axes)
  std::array<bool, 3> trivial_{};
  std::array<double, 3> h_{};    // spacing [m]
  std::array<double, 3> ih2_{};  // 1 / h^2 [1/m^2]
  std::array<int, 3> live_{};    // the non-trivial axes
  int nlive_ = 0;
};

}  // namespace proppant::cfd
