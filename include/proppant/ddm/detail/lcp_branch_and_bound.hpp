#pragma once
/// \file
/// Internal: a complete solve of a small linear complementarity problem
///   y = q + M z,  y >= 0,  z >= 0,  y_i z_i = 0            (LCP(q, M), M any square matrix)
/// by branch and bound over the complementary pairs (the enumerative method of Judice &
/// Faustino 1992, "A computational analysis of LCP methods", sec. 3; Cottle, Pang & Stone 1992,
/// sec. 4.9): a node fixes some z_i = 0 ("closed") and some y_i = 0 ("open"); its linear
/// programme asks whether any z >= 0 with y >= 0 meets the fixings. An infeasible node holds no
/// solution, so an exhausted tree proves that the LCP has none (even when it is feasible, which
/// for a matrix that is not copositive-plus does not imply solvability); otherwise the node's
/// vertex is either complementary (a solution) or a pair with z_i y_i > 0 is branched on.
/// Every node also tries the complementary basis its vertex suggests (closed where y_i > z_i)
/// by one linear solve, which usually ends the search after a few nodes.
/// The node LPs are phase-one programmes (min t: constraints relaxed by t), solved exactly as
/// the LCP of their optimality conditions (skew-symmetric, so Lemke's method solves it).
/// Include "proppant/ddm/non_penetration.hpp" instead.

#include <algorithm>
#include <cmath>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/ddm/detail/lemke.hpp"

namespace proppant::ddm::detail {

/// Phase-one LP  min t  s.t.  B x + t >= h (each row), x >= 0, t >= 0, solved as the LCP of its
/// KKT conditions. Returns t* (< 0: Lemke failed, which an LP with an optimum does not allow)
/// and the optimal x. B and h should be scaled to O(1).
inline double phase_one(const MatX& B, const VecX& h, VecX& x) {
  const Index m = B.rows(), nv = B.cols() + 1;  // x and t
  MatX K = MatX::Zero(nv + m, nv + m);
  VecX c = VecX::Zero(nv + m);
  c[nv - 1] = 1.0;  // objective t
  K.block(0, nv, nv - 1, m) = -B.transpose();
  K.block(nv - 1, nv, 1, m) = -VecX::Ones(m).transpose();
  K.block(nv, 0, m, nv - 1) = B;
  K.block(nv, nv - 1, m, 1) = VecX::Ones(m);
  c.tail(m) = -h;
  const LemkeResult r = lemke(K, c);
  x = r.z.head(nv - 1);
  if (!r.solved) return -1.0;
  return r.z[nv - 1];
}

/// Outcome of the branch and bound.
struct LcpSearchResult {
  bool solved = false;      ///< z is a solution
  bool exhausted = false;   ///< the whole tree was searched: no solution exists
  int nodes = 0;            ///< LPs solved
  bool lp_failure = false;  ///< a node LP could not be solved (that subtree is undecided)
  VecX z;
};

/// Complete search for a solution of LCP(q, M); at most `max_nodes` node LPs.
/// Tolerances are relative to the scales max|q| and max|M| (1e-9 on feasibility).
inline LcpSearchResult lcp_branch_and_bound(const MatX& M, const VecX& q, int max_nodes = 20000) {
  const Index n = q.size();
  LcpSearchResult res;
  res.z = VecX::Zero(n);
  if (n == 0 || q.minCoeff() >= 0.0) {
    res.solved = true;
    return res;
  }
  const double qs = q.cwiseAbs().maxCoeff();
  const double ms = std::max(M.cwiseAbs().maxCoeff(), 1e-300);
  const MatX Ms = M / ms;  // z = (qs / ms) z', y = qs y': y' = q' + Ms z'
  const VecX qn = q / qs;
  const double tol = 1e-9;
  // Whether z' (scaled) solves the scaled LCP to round-off.
  auto is_solution = [&](const VecX& z) {
    if (!z.allFinite() || z.minCoeff() < 0.0) return false;
    const VecX y = qn + Ms * z;
    const double zs = std::max(1.0, z.cwiseAbs().maxCoeff());
    if (y.minCoeff() < -1e-12 * zs) return false;
    for (Index i = 0; i < n; ++i)
      if (std::abs(z[i] * y[i]) > 1e-12 * zs) return false;
    return true;
  };
  // The complementary basis with closed set C: z_C = 0, y_O = 0 (one LU).
  auto try_basis = [&](const std::vector<char>& closed) {
    std::vector<Index> O;
    for (Index i = 0; i < n; ++i)
      if (!closed[static_cast<std::size_t>(i)]) O.push_back(i);
    VecX z = VecX::Zero(n);
    if (!O.empty()) {
      Eigen::PartialPivLU<MatX> lu(Ms(O, O));
      const VecX zO = lu.solve(-qn(O));
      if (!zO.allFinite() || zO.minCoeff() < 0.0) return false;
      z(O) = zO;
    }
    if (!is_solution(z)) return false;
    res.z = z * (qs / ms);
    res.solved = true;
    return true;
  };
  // fix[i]: 0 free, 1 z_i = 0 (closed), 2 y_i = 0 (open).
  std::vector<std::vector<char>> stack{std::vector<char>(static_cast<std::size_t>(n), 0)};
  while (!stack.empty()) {
    if (res.nodes >= max_nodes) return res;
    const std::vector<char> fix = std::move(stack.back());
    stack.pop_back();
    std::vector<Index> F, Y;  // columns kept (z not fixed to 0), rows fixed y = 0
    for (Index i = 0; i < n; ++i) {
      if (fix[static_cast<std::size_t>(i)] != 1) F.push_back(i);
      if (fix[static_cast<std::size_t>(i)] == 2) Y.push_back(i);
    }
    const auto nf = static_cast<Index>(F.size()), ny = static_cast<Index>(Y.size());
    MatX B(n + ny, nf);
    VecX h(n + ny);
    B.topRows(n) = Ms(Eigen::all, F);
    h.head(n) = -qn;
    B.bottomRows(ny) = -Ms(Y, F);
    h.tail(ny) = qn(Y);
    VecX xF;
    double t = phase_one(B, h, xF);
    if (t < 0.0) {  // degenerate pivots: retry with unit rows (same feasible set, t* = 0 iff feasible)
      const VecX rn = B.rowwise().lpNorm<Eigen::Infinity>().cwiseMax(h.cwiseAbs()).cwiseMax(1e-300);
      t = phase_one(rn.cwiseInverse().asDiagonal() * B, h.cwiseQuotient(rn), xF);
    }
    ++res.nodes;
    if (t < 0.0) {  // undecided node: the search goes on, but cannot prove that none exists
      res.lp_failure = true;
      continue;
    }
    if (t > tol) continue;  // no z >= 0 meets this node's fixings
    VecX z = VecX::Zero(n);
    z(F) = xF.cwiseMax(0.0);
    if (is_solution(z)) {
      res.z = z * (qs / ms);
      res.solved = true;
      return res;
    }
    const VecX y = qn + Ms * z;
    // The basis the vertex suggests.
    std::vector<char> closed(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      closed[k] = fix[k] == 1 || (fix[k] == 0 && y[i] > z[i]);
    }
    if (try_basis(closed)) return res;
    // Branch on the free pair farthest from complementarity.
    const double zs = std::max(1.0, z.cwiseAbs().maxCoeff());
    Index best = -1;
    double worst = 0.0;
    for (Index i = 0; i < n; ++i) {
      if (fix[static_cast<std::size_t>(i)] != 0) continue;
      const double v = std::min(z[i] / zs, std::max(y[i], 0.0));
      if (best < 0 || v > worst) {
        best = i;
        worst = v;
      }
    }
    if (best < 0) continue;  // everything fixed: the basis test above decided this leaf
    std::vector<char> a = fix, b = fix;
    a[static_cast<std::size_t>(best)] = 1;
    b[static_cast<std::size_t>(best)] = 2;
    // Depth first, the branch the vertex leans to explored first (pushed last).
    if (y[best] > z[best]) {
      stack.push_back(std::move(b));
      stack.push_back(std::move(a));
    } else {
      stack.push_back(std::move(a));
      stack.push_back(std::move(b));
    }
  }
  res.exhausted = !res.lp_failure;
  return res;
}

}  // namespace proppant::ddm::detail
