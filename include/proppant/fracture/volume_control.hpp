#pragma once
/// \file
/// The inviscid limit (mu = 0, the toughness vertex): the fluid pressure is uniform in the crack
/// and the injected volume fixes it (PyFrac 1.1.1, MakeEquationSystem_volumeControl). Unknowns:
/// the channel width changes dw and the pressure p,
///   (C dw)_c - p = -sigma_c - (C w~)_c,     sum_c dw_c = V_in / a - sum_t (w_t - w_t^n) - sum L / a,
/// w~ = (w^n on the channel, the imposed tip widths). Solved as two symmetric positive definite
/// systems on the channel, C x1 = 1 and C x2 = r (conjugate gradients with tile block-Jacobi,
/// ddm/coplanar_operator.hpp), then dw = x2 + p x1 with p from the volume constraint, which
/// therefore holds to round-off whatever the CG tolerance. (PyFrac subtracts the leak-off volume
/// from a sum of widths without dividing by the cell area, design note section 6; here it is
/// divided.)
/// Units: SI.

#include <string>
#include <vector>

#include "proppant/core/solvers/conjugate_gradient.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/coplanar_operator.hpp"
#include "proppant/fracture/elasticity.hpp"

namespace proppant::fracture {

/// Result of the inviscid solve.
struct VolumeControlResult {
  bool converged = false;
  std::string failure;
  int iterations = 0;   ///< CG iterations of both solves
  VecX w;               ///< widths per mesh cell
  double pressure = 0;  ///< uniform fluid pressure [Pa]
};

/// Solve the inviscid step. injected: fluid volume entering during the step [m^3];
/// leak: leak-off volume per mesh cell during the step [m^3].
inline VolumeControlResult solve_volume_control(const Elasticity& el, const std::vector<Index>& channel,
                                                const std::vector<Index>& imposed, const VecX& imposed_width,
                                                const VecX& w_old, const VecX& sigma, double injected,
                                                const VecX& leak, double tolerance = 1e-12) {
  const Mesh& mesh = el.mesh();
  const Index n = mesh.size();
  VolumeControlResult res;
  std::vector<char> active(static_cast<std::size_t>(n), 0);
  for (Index c : channel) active[static_cast<std::size_t>(c)] = 1;
  VecX wb = VecX::Zero(n), Cw;
  for (Index c : channel) wb[c] = w_old[c];
  for (std::size_t k = 0; k < imposed.size(); ++k) wb[imposed[k]] = imposed_width[static_cast<Index>(k)];
  el.apply(wb, Cw);
  VecX ones = VecX::Zero(n), r = VecX::Zero(n);
  for (Index c : channel) {
    ones[c] = 1.0;
    r[c] = -sigma[c] - Cw[c];
  }
  double S = injected / mesh.cell_area();
  for (std::size_t k = 0; k < imposed.size(); ++k)
    S -= imposed_width[static_cast<Index>(k)] - w_old[imposed[k]];
  for (Index c = 0; c < n; ++c) S -= leak[c] / mesh.cell_area();
  const ddm::CoplanarOpeningSystem sys{&el.coplanar_operator(), active};
  const ddm::CoplanarTilePreconditioner pre(sys, 8);
  const CgParams cp{tolerance, 20000};
  VecX x1, x2;
  const CgResult r1 = conjugate_gradient(sys, ones, x1, cp, pre);
  const CgResult r2 = conjugate_gradient(sys, r, x2, cp, pre);
  res.iterations = r1.iterations + r2.iterations;
  if (!r1.converged || !r2.converged) {
    res.failure = "conjugate gradients did not reach " + proppant::detail::format_value(tolerance);
    return res;
  }
  double s1 = 0, s2 = 0;
  for (Index c : channel) {
    s1 += x1[c];
    s2 += x2[c];
  }
  res.pressure = (S - s2) / s1;
  res.w = wb;
  for (Index c : channel) res.w[c] += x2[c] + res.pressure * x1[c];
  res.converged = true;
  return res;
}

}  // namespace proppant::fracture
