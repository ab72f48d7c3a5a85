#pragma once
/// \file
/// Internal: the primal-dual active set of the non-penetration solve (Hintermueller, Ito &
/// Kunisch 2002): close the elements with w < 0, reopen the closed ones with p_c < 0, repeat
/// until the sets stop changing; after a revisited set, one element per step (least-index
/// rule, Murty 1974), which is finite for P-matrix problems only.
/// Include "proppant/ddm/non_penetration.hpp" instead.

#include <algorithm>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/contact_conditions.hpp"

namespace proppant::ddm {
namespace detail {
/// The active-set loop, over any way to solve the reduced system and to apply A.
template <class Contact, class Solve, class Apply>
NonPenetrationSolution active_set_contact(Index n, const VecX& rhs, const std::vector<char>& may_close,
                                          Solve&& solve, Apply&& apply, int max_iterations) {
  NonPenetrationSolution sol;
  sol.closed.assign(static_cast<std::size_t>(n), 0);
  VecX D = VecX::Zero(3 * n);
  const double ptol = 1e-8 * std::max(1.0, rhs.cwiseAbs().maxCoeff());
  std::vector<std::vector<char>> visited;
  bool single_change = false;  // after a cycle: change one element per step (least index)
  for (int it = 0; it < max_iterations; ++it) {
    std::vector<char> free(static_cast<std::size_t>(3 * n), 1);
    for (Index i = 0; i < n; ++i) {
      if (!sol.closed[static_cast<std::size_t>(i)]) continue;
      free[static_cast<std::size_t>(3 * i + 2)] = 0;
      if constexpr (!Contact::shear_free_when_closed) {
        free[static_cast<std::size_t>(3 * i)] = 0;
        free[static_cast<std::size_t>(3 * i + 1)] = 0;
      }
    }
    solve(free, D);
    sol.active_set_iterations = it + 1;
    VecX AD;
    apply(D, AD);
    const VecX residual = rhs - AD;
    double wscale = 0.0;
    for (Index i = 0; i < n; ++i) wscale = std::max(wscale, std::abs(D[3 * i + 2]));
    const double wtol = 1e-10 * wscale;
    // Violations: open with w < 0 (D3 > 0), closed with p_c < 0; scaled to compare the two.
    Index worst = -1, first = -1;
    double worst_violation = 0.0;
    std::vector<char> next = sol.closed;
    for (Index i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (!may_close[k]) continue;
      double v = 0.0;
      if (!sol.closed[k] && D[3 * i + 2] > wtol) v = D[3 * i + 2] / std::max(wscale, 1e-300);
      if (sol.closed[k] && residual[3 * i + 2] < -ptol)
        v = -residual[3 * i + 2] / std::max(1.0, rhs.cwiseAbs().maxCoeff());
      if (v > 0) {
        if (first < 0) first = i;
        next[k] = !sol.closed[k];
        if (v > worst_violation) {
          worst_violation = v;
          worst = i;
        }
      }
    }
    if (worst < 0) {
      sol.displacement_discontinuity = D;
      sol.contact_pressure = VecX::Zero(n);
      for (Index i = 0; i < n; ++i)
        if (sol.closed[static_cast<std::size_t>(i)]) sol.contact_pressure[i] = residual[3 * i + 2];
      return sol;
    }
    visited.push_back(sol.closed);
    if (!single_change) {
      for (const auto& v : visited) single_change = single_change || v == next;
    }
    if (single_change) {  // least-index rule: finite for P-matrix LCPs (Murty 1974)
      const auto k = static_cast<std::size_t>(first);
      sol.closed[k] = !sol.closed[k];
    } else {
      sol.closed = next;
    }
  }
  throw ConvergenceError("solve_with_non_penetration: the active set still changed after " +
                         std::to_string(max_iterations) + " iterations (" + std::string(Contact::name()) +
                         " contact; bonded contact can cycle at the rim of a partly closed fracture)");
}
}  // namespace detail

}  // namespace proppant::ddm
