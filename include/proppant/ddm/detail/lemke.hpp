#pragma once
/// \file
/// Internal: Lemke's complementary pivoting method for the linear complementarity problem
///   y = q + M z,   y >= 0,  z >= 0,  y^T z = 0          (LCP(q, M), M any square matrix)
/// (Lemke 1965; Cottle, Pang & Stone, "The Linear Complementarity Problem", 1992, sec. 4.4),
/// with the covering vector d = 1 and the lexicographic minimum-ratio rule, which rules out
/// cycling on degenerate problems (so the method always stops after finitely many pivots).
/// It stops either with a solution (the artificial variable z0 leaves the basis) or on a
/// secondary ray; the latter cannot happen when M is copositive-plus and the LCP is feasible,
/// nor when M is a P-matrix, but for a general M it can. The caller checks `solved`.
/// Include "proppant/ddm/non_penetration.hpp" instead.
///
/// Dense tableau [I, -M, -d | q] with a basis index per row: O(n^2) per pivot, n <= a few
/// thousand. The problem is scaled (q by max|q|, M by max|M|) so that the pivot tolerances are
/// relative.

#include <algorithm>
#include <cmath>
#include <vector>

#include "proppant/core/types.hpp"

namespace proppant::ddm::detail {

struct LemkeResult {
  bool solved = false;  ///< false: secondary ray or pivot limit
  bool ray = false;     ///< stopped on a secondary ray
  int pivots = 0;
  VecX z;                     ///< solution (n)
  VecX y;                     ///< q + M z (n), from the tableau
  std::vector<char> z_basic;  ///< per index: z_i basic (1) or y_i basic (0) at exit
};

/// Solve LCP(q, M). `max_pivots` <= 0 means 50 n + 100.
inline LemkeResult lemke(const MatX& M, const VecX& q, int max_pivots = 0) {
  const Index n = q.size();
  LemkeResult res;
  res.z = VecX::Zero(n);
  res.y = q;
  res.z_basic.assign(static_cast<std::size_t>(n), 0);
  if (n == 0 || q.minCoeff() >= 0.0) {
    res.solved = true;
    return res;
  }
  const double qs = q.cwiseAbs().maxCoeff();
  const double ms = std::max(M.cwiseAbs().maxCoeff(), 1e-300);
  const double zs = qs / ms;  // z = zs z', y = qs y'
  // Columns: 0..n-1 y, n..2n-1 z, 2n z0; rhs separate. Row-major for cheap row operations.
  const Index nc = 2 * n + 1;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> T =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>::Zero(n, nc);
  VecX rhs = q / qs;
  for (Index i = 0; i < n; ++i) {
    T(i, i) = 1.0;
    for (Index j = 0; j < n; ++j) T(i, n + j) = -M(i, j) / ms;
    T(i, 2 * n) = -1.0;
  }
  std::vector<Index> basis(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) basis[static_cast<std::size_t>(i)] = i;
  const Index z0 = 2 * n;
  const double piv_tol = 1e-11;

  auto pivot = [&](Index r, Index e) {
    const double p = T(r, e);
    T.row(r) /= p;
    rhs[r] /= p;
    for (Index i = 0; i < n; ++i) {
      if (i == r) continue;
      const double f = T(i, e);
      if (f == 0.0) continue;
      T.row(i) -= f * T.row(r);
      rhs[i] -= f * rhs[r];
    }
    basis[static_cast<std::size_t>(r)] = e;
    ++res.pivots;
  };
  // Lexicographic comparison of rows i and k for the ratio test of column e: (rhs, B^-1) / col.
  // B^-1 sits in the y columns (they started as the identity).
  auto lex_less = [&](Index i, Index k, Index e) {
    const double ci = T(i, e), ck = T(k, e);
    const double a = rhs[i] / ci, b = rhs[k] / ck;
    const double tol = 1e-13 * std::max({1.0, std::abs(a), std::abs(b)});
    if (a < b - tol) return true;
    if (a > b + tol) return false;
    for (Index j = 0; j < n; ++j) {
      const double x = T(i, j) / ci, y = T(k, j) / ck;
      const double t = 1e-13 * std::max({1.0, std::abs(x), std::abs(y)});
      if (x < y - t) return true;
      if (x > y + t) return false;
    }
    return i < k;
  };

  // First pivot: z0 enters at the most negative q_i (lexicographic ties), all of rhs >= 0 then.
  Index r = 0;
  for (Index i = 1; i < n; ++i) {
    if (rhs[i] < rhs[r] - 1e-13) r = i;
  }
  Index leaving = basis[static_cast<std::size_t>(r)];
  pivot(r, z0);
  const int limit = max_pivots > 0 ? max_pivots : static_cast<int>(50 * n + 100);
  while (res.pivots < limit) {
    const Index enter = leaving < n ? leaving + n : leaving - n;  // complement
    Index best = -1;
    for (Index i = 0; i < n; ++i) {
      if (T(i, enter) <= piv_tol) continue;
      if (best < 0 || lex_less(i, best, enter)) best = i;
    }
    if (best < 0) {
      res.ray = true;
      break;
    }
    // Prefer z0 leaving on a ratio tie: that ends the path at a solution.
    for (Index i = 0; i < n; ++i) {
      if (basis[static_cast<std::size_t>(i)] != z0 || T(i, enter) <= piv_tol) continue;
      const double a = rhs[i] / T(i, enter), b = rhs[best] / T(best, enter);
      if (a <= b + 1e-13 * std::max(1.0, std::abs(b))) best = i;
    }
    leaving = basis[static_cast<std::size_t>(best)];
    pivot(best, enter);
    if (leaving == z0) {
      res.solved = true;
      break;
    }
  }
  res.z.setZero();
  for (Index i = 0; i < n; ++i) {
    const Index v = basis[static_cast<std::size_t>(i)];
    const double x = std::max(0.0, rhs[i]);
    if (v >= n && v < 2 * n) {
      res.z[v - n] = x * zs;
      res.z_basic[static_cast<std::size_t>(v - n)] = 1;
    }
  }
  res.y = q + M * res.z;
  return res;
}

/// Primal-dual active set on LCP(q, M) itself (Hintermueller, Ito & Kunisch 2002; Murty's
/// least-index rule after a revisited set): z_i > 0 on the set B, M_BB z_B = -q_B. Cheap and
/// exact when it settles (it always does for P-matrices); for other M it may cycle, and then
/// gives up after `max_iterations` (solved = false) so that Lemke can take over.
inline LemkeResult lcp_active_set(const MatX& M, const VecX& q, int max_iterations = 50) {
  const Index n = q.size();
  LemkeResult res;
  res.z = VecX::Zero(n);
  res.z_basic.assign(static_cast<std::size_t>(n), 0);
  const double tol = 1e-13;
  const double qs = std::max(q.cwiseAbs().maxCoeff(), 1e-300);
  std::vector<char> basic(static_cast<std::size_t>(n), 1);  // start all open, as the old solve
  std::vector<std::vector<char>> visited;
  bool single = false;
  for (int it = 0; it < max_iterations; ++it) {
    std::vector<Index> B;
    for (Index i = 0; i < n; ++i)
      if (basic[static_cast<std::size_t>(i)]) B.push_back(i);
    VecX z = VecX::Zero(n);
    if (!B.empty()) {
      const VecX zB = M(B, B).partialPivLu().solve(-q(B));
      if (!zB.allFinite()) break;
      z(B) = zB;
    }
    const VecX y = q + M * z;
    const double zs = std::max(z.cwiseAbs().maxCoeff(), 1e-300);
    std::vector<char> next = basic;
    Index first = -1;
    for (Index i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const bool bad = basic[k] ? z[i] < -tol * zs : y[i] < -tol * qs;
      if (!bad) continue;
      next[k] = !basic[k];
      if (first < 0) first = i;
    }
    if (first < 0) {
      for (Index i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        res.z[i] = basic[k] ? std::max(z[i], 0.0) : 0.0;
        res.z_basic[k] = basic[k];
      }
      res.y = q + M * res.z;
      res.solved = true;
      res.pivots = it + 1;
      return res;
    }
    visited.push_back(basic);
    for (const auto& v : visited) single = single || v == next;
    if (single) {
      basic[static_cast<std::size_t>(first)] = !basic[static_cast<std::size_t>(first)];
    } else {
      basic = next;
    }
  }
  res.y = q;
  return res;
}

}  // namespace proppant::ddm::detail
