#pragma once
/// \file
/// The engine's record of its solid: the faces fixed by the mask and the solid's velocity on
/// them, and what a change of mask does to the flow state (IncompressibleFlow::set_solid_mask).
///
/// Replacing the mask keeps the FFT plans, the pressure, the time history (AB2 terms, previous
/// step) and the controller's gradient. On the faces and cells that change side:
///   - faces that become solid take the solid's velocity (SolidVelocity at the face centre, or 0);
///   - faces that become fluid keep the value they had (the solid's velocity: the "fresh" fluid
///     moves with the body that uncovered it, as in CFDEM's fictitious domain) and restart
///     their Adams-Bashforth history with the current advection term (one Euler step there);
///   - cells that become fluid under the exact treatment take the mean pressure of their fluid
///     neighbours (the immersed treatment has a pressure in every cell already);
/// the next projection makes the field divergence-free on the new geometry. Faces of the box's
/// own boundary keep their boundary condition even where a solid cell touches them.
/// A body moving through the grid changes its staircase a cell at a time, so the force on it
/// jumps when its surface crosses cell centres (a sub-cell solid fraction is the coupling
/// layer's FictitiousDomain, applied through the step hook instead).

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/momentum_solve.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/cfd/stencils.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"

namespace proppant::cfd {

/// The solid faces of one engine and the solid's velocity on them.
class SolidState {
 public:
  /// A solid at rest on the faces of layout L.
  void init(const FaceLayout& L) { list(L, nullptr, nullptr); }

  /// Put the solid's velocity back on its faces (the immersed projection leaves a slip there).
  void restore(VelocityField& u) const {
    for (int c = 0; c < 3; ++c) {
      const auto& f = faces_[c];
      const auto& v = values_[c];
      if (v.empty()) {
        for (Index q : f) u[c][q] = 0.0;
      } else {
        for (std::size_t e = 0; e < f.size(); ++e) u[c][f[e]] = v[e];
      }
    }
  }

  /// The solid faces of component c (linear indices) and their velocity (empty: all zero).
  const std::vector<Index>& faces(int c) const { return faces_[c]; }
  const std::vector<double>& values(int c) const { return values_[c]; }
  /// Replace the solid's velocity on the faces of component c (a checkpoint's values): empty
  /// (at rest) or one value per face of faces(c); returns false (nothing changed) otherwise.
  bool set_values(int c, std::vector<double> v) {
    if (!v.empty() && v.size() != faces_[c].size()) return false;
    values_[c] = std::move(v);
    return true;
  }

  /// Install a new mask and solid velocity (see the file comment).
  void replace(const MacGrid& grid, const BoxBoundary& bc, FaceLayout& L, MomentumSolver& momentum,
               const SolidMask& mask, SolidVelocity velocity, VelocityField& u, Field3<double>& p,
               VelocityField& expl_old, double time, bool fill_fresh_pressure) {
    const std::array<Index, 3> mc = mask.cells();
    if (mask.any() && mc != grid.cells())
      throw InvalidParameter("IncompressibleFlow::set_solid_mask: the mask has " + std::to_string(mc[0]) +
                             " x " + std::to_string(mc[1]) + " x " + std::to_string(mc[2]) +
                             " cells, the grid " + std::to_string(grid.cells(0)) + " x " +
                             std::to_string(grid.cells(1)) + " x " + std::to_string(grid.cells(2)));
    const std::size_t n = static_cast<std::size_t>(L.storage_size());
    std::array<std::vector<char>, 3> was_active;
    for (int c = 0; c < 3; ++c) {
      was_active[c].assign(n, 0);
      L.for_faces(c, false, [&](Index, Index, Index, Index q) {
        was_active[c][static_cast<std::size_t>(q)] = L.flag(c, q) == FaceFlag::active;
      });
    }
    std::vector<char> was_solid(n, 0);
    L.for_cells(
        [&](Index, Index, Index, Index q) { was_solid[static_cast<std::size_t>(q)] = L.is_solid(q); });

    L.set_mask(mask);
    momentum.relayout(L);
    list(L, velocity ? &velocity : nullptr, &grid);
    restore(u);
    const GhostFiller gh(grid, bc, L);
    gh.velocity_all(u, time, false);
    for (int c = 0; c < 3; ++c)
      L.for_active(c, [&](Index q) {
        if (!was_active[c][static_cast<std::size_t>(q)]) expl_old[c][q] = -stencil::advection(L, u, c, q);
      });
    if (fill_fresh_pressure) {
      L.for_cells([&](Index, Index, Index, Index q) {
        if (!was_solid[static_cast<std::size_t>(q)] || L.is_solid(q)) return;
        double sum = 0.0;
        int count = 0;
        for (int a = 0; a < 3; ++a)
          for (const Index qn : {q - L.stride(a), q + L.stride(a)})
            if (!L.is_solid(qn) && !was_solid[static_cast<std::size_t>(qn)]) {
              sum += p[qn];
              ++count;
            }
        p[q] = count > 0 ? sum / count : 0.0;
      });
      gh.pressure(p, false);
    }
  }

 private:
  void list(const FaceLayout& L, const SolidVelocity* velocity, const MacGrid* grid) {
    for (int c = 0; c < 3; ++c) {
      faces_[c].clear();
      values_[c].clear();
      if (!L.masked()) continue;
      L.for_faces(c, false, [&](Index i, Index j, Index k, Index q) {
        if (!L.solid_face(c, q)) return;
        faces_[c].push_back(q);
        if (velocity) values_[c].push_back((*velocity)(grid->face_centre(c, i, j, k))[c]);
      });
    }
  }

  std::array<std::vector<Index>, 3> faces_;
  std::array<std::vector<double>, 3> values_;
};

}  // namespace proppant::cfd
