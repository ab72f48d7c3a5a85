#pragma once
/// \file
/// Bounded transport of cell-centred scalars (k and epsilon of the k-epsilon closure) on the
/// MAC grid: which kind each cell face is, and one explicit step of
///     d phi/dt + u . grad phi = div(D grad phi)
/// with first-order upwind advection (face velocities of the MAC grid, which are divergence-free
/// after the projection) and central diffusion (face diffusivity the mean of the two cells).
///
/// Written in the non-conservative upwind form
///     phi_P' = phi_P + dt sum_faces (F_in / h + D_f / h^2) (phi_N - phi_P),
/// F_in = the face velocity flowing into P (0 if it leaves), which equals the conservative
/// upwind scheme for div u = 0. Every coefficient is >= 0, so for dt sum (F_in/h + D_f/h^2) <= 1
/// the new value is a convex combination of old ones: bounded, positive, no new extrema
/// (positivity of k and epsilon). rate() gives that sum; the k-epsilon step sub-cycles to stay
/// below 1. The ghost cell beyond an inflow face holds the inflow value of the scalar (a face
/// value: half a cell away, so the diffusive coefficient doubles there); beyond a periodic face
/// the wrapped value. Open faces carry no flux (zero gradient); walls and solid cells carry none
/// either (WallScalar::zero_flux, the wall-function model) or hold phi = 0 on the wall face,
/// half a cell away (WallScalar::zero_value, the low-Re model's k = 0 and eps~ = 0), which adds
/// 2 D_P / h^2 (0 - phi_P) and keeps the step a convex combination (with the value 0).
/// Units: phi any, u [m/s], D [m^2/s], dt [s].

#include <algorithm>
#include <array>
#include <cstdint>
#include <variant>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/core/field.hpp"

namespace proppant::cfd {

/// What lies across one face of a cell, for a cell-centred scalar.
enum class CellFaceKind : std::uint8_t {
  none,      ///< trivial axis (one periodic cell): no face
  interior,  ///< a fluid cell (periodic neighbours included)
  wall,      ///< a box wall (no-slip, moving, porous) or a solid cell
  inflow,    ///< a box Inflow face: Dirichlet value in the ghost cell
  open       ///< an Outflow / ConstantPressure / VelocityOutlet face: zero gradient
};

/// The kinds of the six faces of every fluid cell.
class CellFaces {
 public:
  CellFaces() = default;

  CellFaces(const FaceLayout& L, const BoxBoundary& bc) {
    kinds_.assign(static_cast<std::size_t>(L.storage_size()), {});
    std::array<Index, 3> n{L.n(0), L.n(1), L.n(2)};
    L.for_cells([&](Index i, Index j, Index k, Index q) {
      auto& f = kinds_[static_cast<std::size_t>(q)];
      f.fill(CellFaceKind::none);
      if (L.is_solid(q)) return;
      const std::array<Index, 3> idx{i, j, k};
      for (int a = 0; a < 3; ++a) {
        if (L.trivial(a)) continue;
        for (int s = 0; s < 2; ++s) {
          const Index in = idx[a] + (s == 0 ? -1 : 1);
          CellFaceKind kind = CellFaceKind::interior;
          if (!L.periodic(a) && (in < 0 || in >= n[a])) {
            const auto& cond = bc.at(a, s);
            if (std::holds_alternative<Inflow>(cond)) {
              kind = CellFaceKind::inflow;
            } else if (L.zero_gradient_tangential(a, s)) {  // open faces and VelocityOutlet
              kind = CellFaceKind::open;
            } else {
              kind = CellFaceKind::wall;
            }
          } else if (L.is_solid(q + (s == 0 ? -L.stride(a) : L.stride(a)))) {
            kind = CellFaceKind::wall;
          }
          f[static_cast<std::size_t>(2 * a + s)] = kind;
        }
      }
    });
  }

  CellFaceKind kind(Index q, int a, int s) const {
    return kinds_[static_cast<std::size_t>(q)][static_cast<std::size_t>(2 * a + s)];
  }
  /// Whether fluid cell q has a wall face.
  bool near_wall(Index q) const {
    for (auto k : kinds_[static_cast<std::size_t>(q)])
      if (k == CellFaceKind::wall) return true;
    return false;
  }

 private:
  std::vector<std::array<CellFaceKind, 6>> kinds_;
};

/// What a wall (box wall or solid cell) imposes on a cell-centred scalar.
enum class WallScalar : std::uint8_t {
  zero_flux,  ///< no flux (zero gradient)
  zero_value  ///< phi = 0 on the wall face (Dirichlet, half a cell from the centre)
};

namespace scalar_transport {

/// sum over the faces of P of (F_in / h + D_f / h^2) [1/s]: one explicit step is bounded for
/// dt * rate <= 1.
inline double rate(const FaceLayout& L, const CellFaces& F, const VelocityField& u,
                   const Field3<double>& diffusivity, Index q, WallScalar wall = WallScalar::zero_flux) {
  double r = 0.0;
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.stride(a);
    const double h = L.h(a);
    for (int s = 0; s < 2; ++s) {
      const CellFaceKind kind = F.kind(q, a, s);
      if (kind == CellFaceKind::wall && wall == WallScalar::zero_value) {
        r += 2.0 * diffusivity[q] / (h * h);
        continue;
      }
      if (kind != CellFaceKind::interior && kind != CellFaceKind::inflow) continue;
      const Index qn = s == 0 ? q - sa : q + sa;
      const double inflow = s == 0 ? std::max(u[a][q], 0.0) : std::max(-u[a][q + sa], 0.0);
      const double d =
          kind == CellFaceKind::interior ? 0.5 * (diffusivity[q] + diffusivity[qn]) : 2.0 * diffusivity[q];
      r += inflow / h + d / (h * h);
    }
  }
  return r;
}

/// out = phi + dt [upwind advection + diffusion] at fluid cell q (ghosts of phi filled: periodic
/// wrap and inflow values).
inline double step(const FaceLayout& L, const CellFaces& F, const VelocityField& u, const Field3<double>& phi,
                   const Field3<double>& diffusivity, double dt, Index q,
                   WallScalar wall = WallScalar::zero_flux) {
  double change = 0.0;
  const double p = phi[q];
  for (int ia = 0; ia < L.nlive(); ++ia) {
    const int a = L.live(ia);
    const Index sa = L.stride(a);
    const double h = L.h(a);
    for (int s = 0; s < 2; ++s) {
      const CellFaceKind kind = F.kind(q, a, s);
      if (kind == CellFaceKind::wall && wall == WallScalar::zero_value) {
        change -= 2.0 * diffusivity[q] / (h * h) * p;
        continue;
      }
      if (kind != CellFaceKind::interior && kind != CellFaceKind::inflow) continue;
      const Index qn = s == 0 ? q - sa : q + sa;
      const double inflow = s == 0 ? std::max(u[a][q], 0.0) : std::max(-u[a][q + sa], 0.0);
      const double d =
          kind == CellFaceKind::interior ? 0.5 * (diffusivity[q] + diffusivity[qn]) : 2.0 * diffusivity[q];
      change += (inflow / h + d / (h * h)) * (phi[qn] - p);
    }
  }
  return p + dt * change;
}

}  // namespace scalar_transport

}  // namespace proppant::cfd
