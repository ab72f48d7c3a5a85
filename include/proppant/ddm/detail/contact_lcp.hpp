#pragma once
/// \file
/// Internal: the contact problem of the non-penetration solve as one linear complementarity
/// problem on the constrained elements, solved by Lemke's method, with an infeasibility
/// certificate when Lemke stops on a ray. Include "proppant/ddm/non_penetration.hpp" instead.
///
/// Unknowns D (3N) split into the constrained components v (D3 of every element that may
/// close; with friction also its D1, D2) and the free rest u, whose rows hold A D = b. With
/// X = A_uu^-1 [A_uv, b_u] the residual on the constrained rows is r = b_v - A_vu u - A_vv v =
/// q_v - S v, S = A_vv - A_vu A_uu^-1 A_uv the Schur complement. Per element that may close:
///   frictionless: z = w = -D3 >= 0,  y = p_c = r_3 >= 0,  y z = 0            (LCP(S, q_v))
///   Coulomb (mu): z = (w, s1+, s1-, s2+, s2-), D_k = s_k+ - s_k-, tau_k = r_k, p_c = r_3,
///                 y = (p_c, mu p_c - tau_1, mu p_c + tau_1, mu p_c - tau_2, mu p_c + tau_2)
/// i.e. |tau_k| <= mu p_c on each in-plane axis (the four-sided friction pyramid), slip along
/// +-e_k only where tau_k = +-mu p_c (the friction traction -tau opposes the slip D_k), and an
/// open element (p_c = 0) carries no shear. y = H (q_v - S G z) = q + M z, M = -H S G.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/detail/lemke.hpp"

namespace proppant::ddm::detail {

struct ContactLcp {
  std::vector<Index> constrained;  ///< indices into D of v
  std::vector<Index> free;         ///< indices into D of u
  std::vector<Index> elements;     ///< elements that may close
  int vars_per_element = 1;        ///< 1 frictionless, 5 Coulomb
  double friction = 0.0;
  MatX M;
  VecX q;
  MatX X_uv;  ///< A_uu^-1 A_uv
  VecX x_b;   ///< A_uu^-1 b_u
};

/// Build the LCP from a dense A (one LU of A_uu, multiple right-hand sides).
inline ContactLcp build_contact_lcp(const MatX& A, const VecX& b, const std::vector<char>& may_close,
                                    bool frictional, double mu) {
  ContactLcp lcp;
  lcp.vars_per_element = frictional ? 5 : 1;
  lcp.friction = mu;
  const Index n = A.rows() / 3;
  for (Index i = 0; i < n; ++i) {
    const bool c = may_close[static_cast<std::size_t>(i)] != 0;
    if (c) lcp.elements.push_back(i);
    for (Index k = 0; k < 3; ++k) {
      const bool is_v = c && (frictional || k == 2);
      (is_v ? lcp.constrained : lcp.free).push_back(3 * i + k);
    }
  }
  const auto& V = lcp.constrained;
  const auto& U = lcp.free;
  MatX S = A(V, V);
  VecX qv = b(V);
  if (!U.empty()) {
    const Eigen::PartialPivLU<MatX> lu(A(U, U));
    lcp.X_uv = lu.solve(A(U, V));
    lcp.x_b = lu.solve(b(U));
    S.noalias() -= A(V, U) * lcp.X_uv;
    qv.noalias() -= A(V, U) * lcp.x_b;
  }
  if (!frictional) {  // z = w = -v, y = r = q_v + S z
    lcp.M = std::move(S);
    lcp.q = std::move(qv);
    return lcp;
  }
  const Index m = static_cast<Index>(lcp.elements.size());
  MatX G = MatX::Zero(3 * m, 5 * m), H = MatX::Zero(5 * m, 3 * m);
  for (Index e = 0; e < m; ++e) {
    G(3 * e + 2, 5 * e) = -1.0;  // D3 = -w
    G(3 * e + 0, 5 * e + 1) = 1.0;
    G(3 * e + 0, 5 * e + 2) = -1.0;
    G(3 * e + 1, 5 * e + 3) = 1.0;
    G(3 * e + 1, 5 * e + 4) = -1.0;
    H(5 * e, 3 * e + 2) = 1.0;
    for (int k = 0; k < 2; ++k) {
      H(5 * e + 1 + 2 * k, 3 * e + k) = -1.0;
      H(5 * e + 1 + 2 * k, 3 * e + 2) = mu;
      H(5 * e + 2 + 2 * k, 3 * e + k) = 1.0;
      H(5 * e + 2 + 2 * k, 3 * e + 2) = mu;
    }
  }
  lcp.M = -(H * S * G);
  lcp.q = H * qv;
  return lcp;
}

/// Constrained components v of D from the LCP variables z.
inline VecX constrained_values(const ContactLcp& lcp, const VecX& z) {
  const Index m = static_cast<Index>(lcp.elements.size());
  if (lcp.vars_per_element == 1) return -z;
  VecX v(3 * m);
  for (Index e = 0; e < m; ++e) {
    v[3 * e + 2] = -z[5 * e];
    v[3 * e + 0] = z[5 * e + 1] - z[5 * e + 2];
    v[3 * e + 1] = z[5 * e + 3] - z[5 * e + 4];
  }
  return v;
}

/// Full D from v (u = A_uu^-1 (b_u - A_uv v)).
inline VecX assemble_discontinuity(const ContactLcp& lcp, const VecX& v, Index size) {
  VecX D = VecX::Zero(size);
  D(lcp.constrained) = v;
  if (!lcp.free.empty()) D(lcp.free) = lcp.x_b - lcp.X_uv * v;
  return D;
}

/// Phase-one linear programme  min t  s.t.  q + M z + t 1 >= 0, z >= 0, t >= 0  (scaled), solved
/// as the LCP of its optimality conditions (skew-symmetric matrix, so Lemke solves it). Returns
/// the least uniform shift t* that makes the complementarity problem feasible, in the units of
/// q: t* > 0 (returned only once the dual Farkas certificate has been checked) proves that
/// LCP(q, M) has no solution at all (no z >= 0 gives y >= 0); -1: undecided.
inline double infeasibility_shift(const MatX& M, const VecX& q) {
  const Index n = q.size();
  const double qs = std::max(q.cwiseAbs().maxCoeff(), 1e-300);
  const double ms = std::max(M.cwiseAbs().maxCoeff(), 1e-300);
  // x = (z', t') with z = (qs/ms) z', t = qs t'; constraints B x >= h: [M/ms, 1] x >= -q/qs.
  const Index nx = n + 1;
  MatX K = MatX::Zero(nx + n, nx + n);
  VecX c = VecX::Zero(nx + n);
  c[n] = 1.0;  // objective: t'
  K.block(0, nx, n, n) = -(M / ms).transpose();
  K.block(n, nx, 1, n) = -VecX::Ones(n).transpose();
  K.block(nx, 0, n, n) = M / ms;
  K.block(nx, n, n, 1) = VecX::Ones(n);
  c.tail(n) = q / qs;
  const LemkeResult r = lemke(K, c);
  if (!r.solved) return -1.0;  // should not happen for an LP with an optimum
  const double t = r.z[n];
  if (t <= 0.0) return 0.0;
  // Check the Farkas certificate independently: the duals lambda >= 0 satisfy M^T lambda <= 0
  // and q^T lambda < 0, so lambda^T (q + M z) < 0 for every z >= 0.
  const VecX lambda = r.z.tail(n);
  const double ls = std::max(lambda.cwiseAbs().maxCoeff(), 1e-300);
  const double mt = ((M / ms).transpose() * lambda).maxCoeff() / ls;
  const double qt = (q / qs).dot(lambda) / ls;
  if (mt > 1e-10 || qt >= -1e-10) return -1.0;  // not proven
  return t * qs;
}

}  // namespace proppant::ddm::detail
