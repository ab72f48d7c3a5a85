#pragma once
/// \file
/// Row-wise evaluation of the prescribed-velocity solve's operator (cfd/prescribed_velocity.hpp)
/// for a constant implicit viscosity on an unmasked layout: the fictitious domain's usual case.
///
/// There the operator's rows are the interior stencil everywhere, so the Laplacian of a whole
/// grid row comes from stencil::laplacian_row (contiguous, vectorisable) instead of one
/// stencil::diffusion call per unknown through the viscosity policy. The arithmetic is the same
/// (the per-axis sum in the same order, then eta times it, then beta times that): the result is
/// bitwise that of the generic path, so a step gives the same numbers; the unknowns are walked
/// in for_active order (rows along x, y, then z), which is the order of the packed vectors.
/// Measured on the one-sphere 48^3 fictitious-domain step: the prescribed solve 2.53e8 -> 1.45e8
/// instructions (docs/performance.md, coupling section).

#include <cstddef>
#include <vector>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/stencils.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd::detail {

/// f(q0, n, lap): for every grid row of component c's unknowns of an unmasked layout (first
/// linear index q0, n faces), lap[i] = the Laplacian sum of x at q0 + i (ghosts filled).
template <class F>
void for_laplacian_rows(const FaceLayout& L, int c, const Field3<double>& x, std::vector<double>& lap,
                        F&& f) {
  Index lo[3] = {0, 0, 0};
  const Index hi[3] = {L.n(0), L.n(1), L.n(2)};
  if (!L.periodic(c)) lo[c] = 1;
  const Index n = hi[0] - lo[0];
  lap.resize(static_cast<std::size_t>(n));
  for (Index k = lo[2]; k < hi[2]; ++k)
    for (Index j = lo[1]; j < hi[1]; ++j) {
      const Index q0 = L.linear(lo[0], j, k);
      stencil::laplacian_row(L, x, q0, n, lap.data());
      f(q0, n, lap.data());
    }
}

/// Contiguous stretches of the packed unknowns: unknowns k0 .. k0 + len - 1 are the faces
/// q0 .. q0 + len - 1 (one grid row has one stretch, or several where fixed faces cut it).
struct UnknownRun {
  Index k0, q0, len;
};

/// The runs of `unknowns` (sorted linear indices). A run never crosses a grid row: the storage
/// rows are separated by ghost faces, which are never unknowns.
inline void unknown_runs(const std::vector<Index>& unknowns, std::vector<UnknownRun>& runs) {
  runs.clear();
  for (std::size_t k = 0; k < unknowns.size(); ++k) {
    const Index q = unknowns[k];
    if (!runs.empty() && q == runs.back().q0 + runs.back().len)
      ++runs.back().len;
    else
      runs.push_back({static_cast<Index>(k), q, 1});
  }
}

/// (I - beta eta L + diag(kappa)) on the packed unknowns (sorted, for_active order) of component
/// c, eta constant, layout unmasked: PenalisedHelmholtz by runs of contiguous unknowns.
struct RowPenalisedHelmholtz {
  const FaceLayout* layout;
  const GhostFiller* ghosts;
  const std::vector<UnknownRun>* runs;
  Index unknowns;
  Field3<double>* scratch;  ///< zero except on the unknowns, boundary faces and ghosts
  const VecX* kappa;
  int component;
  double beta;  ///< theta dt / rho
  double eta;   ///< the constant implicit viscosity
  double time;

  Index size() const { return unknowns; }
  void apply(const VecX& x, VecX& y) const {
    Field3<double>& s = *scratch;
    y.resize(unknowns);
    for (const UnknownRun& r : *runs) {
      const double* __restrict xr = x.data() + r.k0;
      double* __restrict sr = s.data() + r.q0;
      for (Index i = 0; i < r.len; ++i) sr[i] = xr[i];
    }
    ghosts->velocity(component, s, time, true);
    const double* kap = kappa->data();
    for (const UnknownRun& r : *runs) {
      double* __restrict yr = y.data() + r.k0;
      stencil::laplacian_row(*layout, s, r.q0, r.len, yr);
      const double* __restrict sr = s.data() + r.q0;
      const double* __restrict xr = x.data() + r.k0;
      const double* __restrict kr = kap + r.k0;
      for (Index i = 0; i < r.len; ++i) {
        yr[i] = sr[i] - beta * (eta * yr[i]);
        yr[i] += kr[i] * xr[i];
      }
    }
  }
};

}  // namespace proppant::cfd::detail
