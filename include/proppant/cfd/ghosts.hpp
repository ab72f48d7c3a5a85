#pragma once
/// \file
/// Ghost filling of the flow engine: the box-face conditions of boundary_conditions.hpp turned
/// into boundary-face values and ghost values, so that the stencils (stencils.hpp) read
/// neighbours without branches.
///
///   - periodic axes: wrap (index -1 <- n-1, n <- 0, n+1 <- 1); trivial axes: nothing;
///   - velocity normal to a face: the prescribed value on the boundary face (0, wall, inflow,
///     leak), or du/dn = 0 on an open face; the beyond-boundary ghost (read only by diagnostics)
///     is extrapolated linearly;
///   - velocity tangential to a face: mirror ghost 2 w - u (wall value w half-way), or zero
///     gradient on an open face and on a VelocityOutlet (whose normal velocity is prescribed);
///   - cell fields (pressure, potential): Neumann mirror, or Dirichlet 2 p0 - p on open faces.
///
/// Why a runtime variant (BoxBoundary) and not one compile-time type per face: the dispatch
/// happens once per face plane per fill (six planes), never per cell, so it costs nothing
/// measurable, and one engine type then serves every box (a slot, a cavity, an inlet/outlet
/// slot) without a template parameter per face or an instantiation per combination. See
/// docs/design.md.

#include <array>
#include <variant>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// Boundary value of the velocity on face (axis a, side s) at point x [m], time t [s].
inline Vec3 wall_velocity(const BoxBoundary& bc, int a, int s, const Vec3& x, double t) {
  const auto& cond = bc.at(a, s);
  if (const auto* m = std::get_if<MovingWall>(&cond)) return m->velocity;
  if (const auto* in = std::get_if<Inflow>(&cond)) return in->velocity(x, t);
  if (const auto* vo = std::get_if<VelocityOutlet>(&cond)) {
    Vec3 v = Vec3::Zero();  // the normal component only: the tangential ones have zero gradient
    v[a] = vo->velocity(x, t)[a];
    return v;
  }
  if (const auto* pw = std::get_if<PorousWall>(&cond)) {
    Vec3 v = Vec3::Zero();
    v[a] = s == 0 ? -pw->leak_velocity : pw->leak_velocity;
    return v;
  }
  return Vec3::Zero();
}

/// Whether face (a, s) prescribes a velocity that varies over the face and in time (Inflow,
/// VelocityOutlet).
inline bool has_varying_value(const BoxBoundary& bc, int a, int s) {
  const auto& cond = bc.at(a, s);
  return std::holds_alternative<Inflow>(cond) || std::holds_alternative<VelocityOutlet>(cond);
}

/// Whether face (a, s) prescribes a non-zero velocity value (moving wall, inflow, porous wall,
/// velocity outlet).
inline bool has_dirichlet_value(const BoxBoundary& bc, int a, int s) {
  const auto& cond = bc.at(a, s);
  return std::holds_alternative<MovingWall>(cond) || std::holds_alternative<PorousWall>(cond) ||
         has_varying_value(bc, a, s);
}

/// Prescribed pressure of face (a, s) [Pa] (0 unless ConstantPressure).
inline double face_pressure(const BoxBoundary& bc, int a, int s) {
  if (const auto* cp = std::get_if<ConstantPressure>(&bc.at(a, s))) return cp->pressure;
  return 0.0;
}

/// Fills boundary faces and ghosts; a view over the engine's grid, box and layout (hold it only
/// for the duration of a call: it keeps references).
class GhostFiller {
 public:
  GhostFiller(const MacGrid& grid, const BoxBoundary& bc, const FaceLayout& layout)
      : grid_(grid), bc_(bc), l_(layout) {}

  /// The grid and the box-face conditions (read by transported turbulence closures).
  const MacGrid& grid() const { return grid_; }
  const BoxBoundary& boundary() const { return bc_; }
  /// Whether a face prescribes a velocity that may vary in time (Inflow, VelocityOutlet).
  bool has_inflow() const {
    for (int f = 0; f < 6; ++f)
      if (has_varying_value(bc_, f / 2, f % 2)) return true;
    return false;
  }

  /// Periodic wrap of a face or cell field along axis a: index -1 <- n-1, n <- 0, n+1 <- 1.
  void wrap(Field3<double>& fld, int a) const {
    const Index sa = l_.stride(a);
    l_.for_plane(a, [&](Index glo, Index ghi, Index first, Index last) {
      fld[glo] = fld[last];
      fld[ghi] = fld[first];
      fld[ghi + sa] = fld[first + sa];
    });
  }

  /// Boundary faces and ghosts of velocity component c at time t. homogeneous: boundary data
  /// set to zero (the linear part, for Krylov directions). extrapolate_outflow = false keeps the
  /// open faces' normal velocities (the projected outlet values are the result).
  void velocity(int c, Field3<double>& fld, double t, bool homogeneous,
                bool extrapolate_outflow = true) const {
    for (int a = 0; a < 3; ++a) {
      if (l_.periodic(a)) {
        if (!l_.trivial(a)) wrap(fld, a);
        continue;
      }
      const Index sa = l_.stride(a);
      for (int s = 0; s < 2; ++s) {
        const bool open = l_.open(a, s);
        const bool neumann_t = l_.zero_gradient_tangential(a, s);
        const bool valued = !homogeneous && has_dirichlet_value(bc_, a, s);
        // Only an inflow or outlet varies over the face: the other values are taken once per face.
        const bool varies = valued && has_varying_value(bc_, a, s);
        const double w_face = valued && !varies ? wall_velocity(bc_, a, s, Vec3::Zero(), t)[c] : 0.0;
        // Loop over the face plane: the two other axes over their stored ranges.
        const int b = (a + 1) % 3, d = (a + 2) % 3;
        const Index nb = l_.n(b) + (b == c ? 1 : 0), nd = l_.n(d) + (d == c ? 1 : 0);
        for (Index jb = 0; jb < nb; ++jb)
          for (Index jd = 0; jd < nd; ++jd) {
            std::array<Index, 3> idx{};
            idx[b] = jb;
            idx[d] = jd;
            if (a == c) {
              idx[a] = s == 0 ? 0 : l_.n(a);
              const Index q = l_.linear(idx[0], idx[1], idx[2]);
              if (open) {
                if (extrapolate_outflow) fld[q] = fld[s == 0 ? q + sa : q - sa];  // du/dn = 0
              } else {
                fld[q] = varies ? wall_velocity(bc_, a, s, grid_.face_centre(c, idx[0], idx[1], idx[2]), t)[c]
                                : w_face;
              }
              // Beyond-boundary ghost (read only by diagnostics): linear extrapolation.
              const Index g = s == 0 ? q - sa : q + sa;
              fld[g] = 2.0 * fld[q] - fld[s == 0 ? q + sa : q - sa];
            } else {
              idx[a] = s == 0 ? 0 : l_.n(a) - 1;
              const Index qi = l_.linear(idx[0], idx[1], idx[2]);
              const Index g = s == 0 ? qi - sa : qi + sa;
              if (neumann_t) {
                fld[g] = fld[qi];
              } else {
                double w = w_face;
                if (varies) {
                  Vec3 x = grid_.face_centre(c, idx[0], idx[1], idx[2]);
                  x[a] = s == 0 ? grid_.origin()[a] : grid_.origin()[a] + grid_.length(a);
                  w = wall_velocity(bc_, a, s, x, t)[c];
                }
                fld[g] = 2.0 * w - fld[qi];
              }
            }
          }
      }
    }
  }

  /// Zero the normal boundary-face planes of component c (index 0 and n_c along c, the other
  /// axes over their stored range): the positions of c's fill that are interior for the other
  /// components.
  void clear_normal_faces(int c, Field3<double>& fld) const {
    if (l_.periodic(c)) return;
    const int b = (c + 1) % 3, d = (c + 2) % 3;
    for (Index jb = -1; jb <= l_.n(b); ++jb)
      for (Index jd = -1; jd <= l_.n(d); ++jd)
        for (Index ic : {Index{0}, l_.n(c)}) {
          std::array<Index, 3> idx{};
          idx[b] = jb;
          idx[d] = jd;
          idx[c] = ic;
          fld[l_.linear(idx[0], idx[1], idx[2])] = 0.0;
        }
  }

  /// All three components (the engine's velocity at time t).
  void velocity_all(VelocityField& u, double t, bool extrapolate_outflow = true) const {
    for (int c = 0; c < 3; ++c) velocity(c, u[c], t, false, extrapolate_outflow);
  }

  /// Pressure-like cell field: periodic wrap, Neumann mirror, Dirichlet (face value, or 0 when
  /// homogeneous: the projection potential).
  void pressure(Field3<double>& fld, bool homogeneous) const {
    for (int a = 0; a < 3; ++a) {
      if (l_.periodic(a)) {
        if (!l_.trivial(a)) wrap(fld, a);
        continue;
      }
      const double plo = homogeneous ? 0.0 : face_pressure(bc_, a, 0);
      const double phi = homogeneous ? 0.0 : face_pressure(bc_, a, 1);
      const bool dlo = l_.open(a, 0);
      const bool dhi = l_.open(a, 1);
      l_.for_plane(a, [&](Index glo, Index ghi, Index first, Index last) {
        fld[glo] = dlo ? 2.0 * plo - fld[first] : fld[first];
        fld[ghi] = dhi ? 2.0 * phi - fld[last] : fld[last];
      });
    }
  }

  /// Cell field with zero-gradient ghosts on every non-periodic face (the viscosity).
  void cell_neumann(Field3<double>& fld) const {
    for (int a = 0; a < 3; ++a) {
      if (l_.periodic(a)) {
        if (!l_.trivial(a)) wrap(fld, a);
        continue;
      }
      l_.for_plane(a, [&](Index glo, Index ghi, Index first, Index last) {
        fld[glo] = fld[first];
        fld[ghi] = fld[last];
      });
    }
  }

  /// Zero-gradient (du/dn = 0) values on the open faces normal to c, copied from the
  /// neighbouring interior face: what the Crank-Nicolson operator assumes there, so that its
  /// explicit half reads the same boundary rule as its implicit half (the projected outlet
  /// values are not an extrapolation; reading them explicitly let the open faces grow at viscous
  /// numbers nu dt / h^2 of order 100).
  void extrapolate_open_faces(int c, Field3<double>& uc) const {
    for_open_faces(c, [&](Index q, Index qi) { uc[q] = uc[qi]; });
  }

  /// Predictor on the open faces normal to c: the pressure-free velocity is extrapolated from the
  /// neighbouring face (du/dn = 0) and the face's own pressure gradient, with the prescribed face
  /// pressure in the ghost of p, is applied (coef = dt / (rho h_c)); the projection then corrects
  /// it. This is what lets ConstantPressure faces (4.8) drive a flow.
  void predict_open_faces(int c, Field3<double>& uc, const Field3<double>& p, double coef) const {
    const Index sc = l_.stride(c);
    for_open_faces(c, [&](Index q, Index qi) {
      const double gp_b = p[q] - p[q - sc];
      const double gp_i = p[qi] - p[qi - sc];
      uc[q] = uc[qi] + coef * (gp_i - gp_b);
    });
  }

 private:
  // f(q, qi) for every Outflow/ConstantPressure face q normal to c, with qi its neighbouring
  // interior face.
  template <class F>
  void for_open_faces(int c, F&& f) const {
    if (l_.periodic(c)) return;
    const Index sc = l_.stride(c);
    for (int s = 0; s < 2; ++s) {
      if (!l_.open(c, s)) continue;
      const int b = (c + 1) % 3, d = (c + 2) % 3;
      for (Index jb = 0; jb < l_.n(b); ++jb)
        for (Index jd = 0; jd < l_.n(d); ++jd) {
          std::array<Index, 3> idx{};
          idx[b] = jb;
          idx[d] = jd;
          idx[c] = s == 0 ? 0 : l_.n(c);
          const Index q = l_.linear(idx[0], idx[1], idx[2]);
          if (l_.flag(c, q) == FaceFlag::outflow) f(q, s == 0 ? q + sc : q - sc);
        }
    }
  }

  const MacGrid& grid_;
  const BoxBoundary& bc_;
  const FaceLayout& l_;
};

}  // namespace proppant::cfd
