#pragma once
/// \file
/// Non-penetration (section 7.3.2): a fracture element cannot have a negative opening
/// w = -D3 (sign convention 7.1). The unconstrained solve of (7.7) returns w < 0 on natural
/// fractures that the hydraulic fracture squeezes shut, which makes the whole solution (W_hyd
/// too) wrong. The constrained problem is a linear complementarity problem (LCP):
///   open element:    A D = sigma_boundary (all three rows),   w >= 0,
///   closed element:  w = 0, contact pressure p_c = sigma_boundary_3 - (A D)_3 >= 0
///                    (compression carried by the faces beyond the fluid pressure).
/// Contact variants (tags):
///  - FrictionlessContact (default): a closed element carries no shear traction and may slide.
///  - CoulombContact{mu}: a closed element carries shear |tau_k| <= mu p_c on each in-plane
///    axis and slips along an axis only where |tau_k| = mu p_c, against the friction traction
///    (the four-sided friction pyramid, exact for slip along an element axis).
///  - BondedContact: a closed element is welded (D = 0).
/// Method. Frictionless and Coulomb: the LCP in the constrained unknowns (detail/contact_lcp.hpp)
/// is solved by the primal-dual active set on the LCP itself (cheap; exact when it settles) and,
/// when that cycles, by Lemke's complementary pivoting, which stops after finitely many pivots
/// (the lexicographic rule rules out cycling) with a solution or a secondary ray. The
/// collocation operator of (7.7) is not symmetric, and where a natural fracture meets the
/// hydraulic fracture at an acute angle its contact Schur complement has negative diagonal
/// entries (not a P-matrix, not copositive): the LCP may then have several solutions, or none.
/// On a ray the phase-one linear programme decides feasibility: if no opening field w >= 0
/// gives p_c >= 0 everywhere the ConvergenceError says so and by how much (the least uniform
/// extra compression that would make the problem solvable) - no method can converge there; if
/// it is feasible the error says that Lemke failed. See docs/ddm.md for the analysis.
/// Frictionless solutions are polished by one linear solve on the closed set Lemke found.
/// Bonded contact keeps the primal-dual active set (Hintermueller, Ito & Kunisch 2002) with
/// Murty's least-index rule after a revisited set: its closed state is not an LCP in the
/// openings and it can cycle at the rim of a partly closed fracture (ConvergenceError).
/// The operator (FFT) overload tries the active set first (frictionless) and falls back to
/// Lemke on the dense matrix built from operator columns when it does not settle.
/// Units: D [m], tractions [Pa], mu [-].

#include <algorithm>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/solvers/gmres.hpp"
#include "proppant/core/solvers/linear_operator.hpp"
#include "proppant/core/solvers/masked_operator.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/contact_conditions.hpp"
#include "proppant/ddm/detail/active_set_contact.hpp"
#include "proppant/ddm/detail/contact_lcp.hpp"
#include "proppant/ddm/solvers/dense_solvers.hpp"

namespace proppant::ddm {

namespace detail {
template <class Contact>
inline constexpr bool uses_lemke = !std::is_same_v<Contact, BondedContact>;

inline std::vector<char> free_mask_for_closed(const std::vector<char>& closed) {
  std::vector<char> free(3 * closed.size(), 1);
  for (std::size_t i = 0; i < closed.size(); ++i)
    if (closed[i]) free[3 * i + 2] = 0;
  return free;
}

/// Lemke on the dense A; `polish(free, D)` re-solves the frictionless system on the closed set
/// found (D holds Lemke's solution on entry).
template <class Polish>
NonPenetrationSolution lemke_contact(const MatX& A, const VecX& rhs, const std::vector<char>& may_close,
                                     bool frictional, double mu, std::string_view name, Polish&& polish) {
  const Index n = A.rows() / 3;
  const ContactLcp lcp = build_contact_lcp(A, rhs, may_close, frictional, mu);
  LemkeResult r = lcp_active_set(lcp.M, lcp.q);
  const bool by_active_set = r.solved;
  if (!r.solved) r = lemke(lcp.M, lcp.q);
  if (!r.solved) {
    const double shift = infeasibility_shift(lcp.M, lcp.q);
    Index negative = 0;
    for (Index k = 0; k < lcp.M.rows(); k += lcp.vars_per_element) negative += lcp.M(k, k) < 0;
    std::string why;
    if (shift > 1e-9 * std::max(1.0, lcp.q.cwiseAbs().maxCoeff())) {
      why =
          "the discrete contact problem has no solution: no openings w >= 0 give a non-negative contact "
          "pressure on every element; it would need an extra uniform compression of " +
          proppant::detail::format_value(shift) + " Pa";
    } else if (shift == 0.0) {
      why = "Lemke's method stopped on a secondary ray although the problem is feasible";
    } else {
      why = "Lemke's method stopped on a secondary ray and feasibility could not be decided";
    }
    throw ConvergenceError("solve_with_non_penetration (" + std::string(name) + " contact): " + why + " (" +
                           std::to_string(negative) + " of " + std::to_string(lcp.elements.size()) +
                           " elements that may close have a negative diagonal of the contact Schur "
                           "complement: collocation near an acute fracture junction; see docs/ddm.md)");
  }
  NonPenetrationSolution sol;
  (by_active_set ? sol.active_set_iterations : sol.lemke_pivots) = r.pivots;
  sol.closed.assign(static_cast<std::size_t>(n), 0);
  for (std::size_t e = 0; e < lcp.elements.size(); ++e) {
    const auto k = static_cast<Index>(e) * lcp.vars_per_element;
    sol.closed[static_cast<std::size_t>(lcp.elements[e])] = r.z[k] == 0.0;
  }
  VecX D = assemble_discontinuity(lcp, constrained_values(lcp, r.z), 3 * n);
  if (!frictional) {
    VecX P = D;
    polish(free_mask_for_closed(sol.closed), P);
    ++sol.active_set_iterations;
    // Keep the polished solution unless it is worse (degenerate pivots).
    const ContactResiduals cl = contact_residuals(A * D, rhs, may_close, D);
    const ContactResiduals cp = contact_residuals(A * P, rhs, may_close, P);
    if (cp.worst() <= std::max(cl.worst(), 1e-12)) D = P;
  }
  sol.displacement_discontinuity = D;
  const VecX res = rhs - A * D;
  sol.contact_pressure = VecX::Zero(n);
  for (Index i = 0; i < n; ++i)
    if (sol.closed[static_cast<std::size_t>(i)]) sol.contact_pressure[i] = res[3 * i + 2];
  return sol;
}

inline void check_sizes(Index rows, Index cols, Index rhs, std::size_t may_close) {
  const Index n = rows / 3;
  if (rows != cols || rows % 3 != 0 || rhs != rows || static_cast<Index>(may_close) != n) {
    throw InvalidParameter("solve_with_non_penetration: A is " + std::to_string(rows) + " x " +
                           std::to_string(cols) + ", rhs has " + std::to_string(rhs) +
                           " rows and may_close " + std::to_string(may_close) +
                           " entries; expected 3N x 3N, 3N and N");
  }
}
}  // namespace detail

/// Solve (7.7) with w >= 0 on every element with may_close[i] != 0 (others unconstrained),
/// dense matrix A. Frictionless / Coulomb: Lemke on the contact LCP, then (frictionless) one
/// solve with `solver` on the closed set. Bonded: active set with `solver`, at most
/// `max_iterations` linear solves.
template <class Contact = FrictionlessContact, DenseSystemSolver Solver = DenseLuSolver>
NonPenetrationSolution solve_with_non_penetration(const MatX& A, const VecX& rhs,
                                                  const std::vector<char>& may_close,
                                                  const Solver& solver = {}, Contact contact = {},
                                                  int max_iterations = 100) {
  detail::check_sizes(A.rows(), A.cols(), rhs.size(), may_close.size());
  auto solve = [&](const std::vector<char>& free, VecX& D) { solver.solve(A, rhs, free, D); };
  if constexpr (detail::uses_lemke<Contact>) {
    return detail::lemke_contact(A, rhs, may_close, !Contact::shear_free_when_closed,
                                 contact.friction_coefficient(), Contact::name(), solve);
  } else {
    return detail::active_set_contact<Contact>(
        A.rows() / 3, rhs, may_close, solve, [&](const VecX& D, VecX& AD) { AD.noalias() = A * D; },
        max_iterations);
  }
}

/// The same with any LinearOperator that also offers diagonal() (e.g. NetworkOperator: FFT on
/// the coplanar part), solved by warm-started Jacobi-GMRES. Frictionless: the active set first
/// (at most `max_iterations` solves); if it does not settle, Lemke on the dense matrix built
/// column by column from the operator (3N products, 72 N^2 bytes). Coulomb: that directly.
template <class Contact = FrictionlessContact, LinearOperator Op>
requires requires(const Op& op) {
  { op.diagonal() } -> std::convertible_to<VecX>;
}
NonPenetrationSolution solve_with_non_penetration(const Op& op, const VecX& rhs,
                                                  const std::vector<char>& may_close,
                                                  const GmresParams& params, Contact contact = {},
                                                  int max_iterations = 100) {
  const Index n = op.size() / 3;
  detail::check_sizes(op.size(), op.size(), rhs.size(), may_close.size());
  const VecX diag = op.diagonal();
  auto solve = [&](const std::vector<char>& free, VecX& D) {
    VecX d = diag, b = rhs;
    mask_rhs_and_diagonal(free, b, d);
    const GmresResult r = gmres(MaskedOperator<Op>{&op, &free}, b, D, params, JacobiPreconditioner(d));
    if (!r.converged) {
      throw ConvergenceError("solve_with_non_penetration: GMRES reached a relative residual " +
                             std::to_string(r.relative_residual) + " after " + std::to_string(r.iterations) +
                             " iterations");
    }
    zero_fixed(free, D);
  };
  auto apply = [&](const VecX& D, VecX& AD) { op.apply(D, AD); };
  if constexpr (!std::is_same_v<Contact, CoulombContact>) {
    try {
      return detail::active_set_contact<Contact>(n, rhs, may_close, solve, apply, max_iterations);
    } catch (const ConvergenceError&) {
      if constexpr (!detail::uses_lemke<Contact>) throw;
    }
  }
  MatX A(op.size(), op.size());
  VecX e = VecX::Zero(op.size()), col;
  for (Index k = 0; k < op.size(); ++k) {
    e[k] = 1.0;
    op.apply(e, col);
    A.col(k) = col;
    e[k] = 0.0;
  }
  return detail::lemke_contact(A, rhs, may_close, !Contact::shear_free_when_closed,
                               contact.friction_coefficient(), Contact::name(), solve);
}

}  // namespace proppant::ddm
