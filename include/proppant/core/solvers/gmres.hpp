#pragma once
/// \file
/// Restarted GMRES(m) with right preconditioning (Saad & Schultz 1986; Saad 2003, alg. 9.5),
/// modified Gram-Schmidt and Givens rotations, for the non-symmetric DDM systems A D = sigma
/// of (7.7). Works on any LinearOperator (dense matrix, FFT coplanar operator, masked systems).
/// The outcome (converged, iterations, relative residual ||b - A x|| / ||b||) is returned; a
/// breakdown on a singular operator (A v in the Krylov space and the Hessenberg matrix singular)
/// returns the best iterate so far with converged = false.

#include <cmath>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/solvers/linear_operator.hpp"
#include "proppant/core/types.hpp"

namespace proppant {

/// GMRES controls.
struct GmresParams {
  double relative_tolerance = 1e-10;  ///< stop when ||b - A x|| <= tol ||b||
  int restart = 80;                   ///< Krylov basis size m before a restart
  int max_iterations = 5000;          ///< total inner iterations (matrix-vector products)
};

/// What GMRES reached.
struct GmresResult {
  bool converged = false;
  int iterations = 0;              ///< inner iterations (= operator applications, less restarts)
  double relative_residual = 0.0;  ///< ||b - A x|| / ||b|| at exit (true residual)
};

/// Solve A x = b; x holds the initial guess on entry (resized to zero if its size is wrong).
template <LinearOperator Op, Preconditioner Pre = IdentityPreconditioner>
GmresResult gmres(const Op& A, const VecX& b, VecX& x, const GmresParams& params = {}, const Pre& M = {}) {
  require_positive("gmres", "relative_tolerance", params.relative_tolerance);
  require_in_range("gmres", "restart", params.restart, 1, 10000);
  require_in_range("gmres", "max_iterations", params.max_iterations, 1, 1e9);
  const Index n = A.size();
  if (x.size() != n) x = VecX::Zero(n);
  GmresResult res;
  const double bnorm = b.norm();
  if (bnorm == 0.0) {
    x.setZero();
    res.converged = true;
    return res;
  }
  const int m = params.restart;
  MatX V(n, m + 1);
  MatX H = MatX::Zero(m + 1, m);
  VecX cs(m), sn(m), g(m + 1), w(n), z(n), r(n);
  A.apply(x, w);
  r = b - w;
  double beta = r.norm();
  while (true) {
    if (beta <= params.relative_tolerance * bnorm) {
      res.converged = true;
      break;
    }
    if (res.iterations >= params.max_iterations) break;
    V.col(0) = r / beta;
    g.setZero();
    g[0] = beta;
    H.setZero();
    int k = 0;
    bool breakdown = false;
    for (; k < m && res.iterations < params.max_iterations; ++k) {
      M.apply_inverse(V.col(k), z);
      A.apply(z, w);
      ++res.iterations;
      for (int i = 0; i <= k; ++i) {  // modified Gram-Schmidt
        H(i, k) = V.col(i).dot(w);
        w -= H(i, k) * V.col(i);
      }
      H(k + 1, k) = w.norm();
      if (H(k + 1, k) > 0) V.col(k + 1) = w / H(k + 1, k);
      for (int i = 0; i < k; ++i) {  // apply previous rotations
        const double t = cs[i] * H(i, k) + sn[i] * H(i + 1, k);
        H(i + 1, k) = -sn[i] * H(i, k) + cs[i] * H(i + 1, k);
        H(i, k) = t;
      }
      const double d = std::hypot(H(k, k), H(k + 1, k));
      if (d == 0.0) {  // A V_k in span(V_0..V_k-1) and H singular: no progress possible
        breakdown = true;
        break;  // use the k columns built so far
      }
      cs[k] = H(k, k) / d;
      sn[k] = H(k + 1, k) / d;
      H(k, k) = d;
      H(k + 1, k) = 0.0;
      g[k + 1] = -sn[k] * g[k];
      g[k] = cs[k] * g[k];
      if (std::abs(g[k + 1]) <= params.relative_tolerance * bnorm || H(k, k) == 0.0) {
        ++k;
        break;
      }
    }
    // Solve the k x k triangular system and update x = x + M^-1 V y.
    if (k > 0) {
      VecX y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
      VecX update = V.leftCols(k) * y;
      M.apply_inverse(update, z);
      x += z;
      A.apply(x, w);
      r = b - w;
      beta = r.norm();
    }
    if (!std::isfinite(beta)) {
      throw ConvergenceError("gmres: the residual became " + std::to_string(beta) + " after " +
                             std::to_string(res.iterations) + " iterations (singular operator?)");
    }
    if (breakdown) {  // singular operator on an invariant Krylov space: report, do not restart
      res.converged = beta <= params.relative_tolerance * bnorm;
      break;
    }
  }
  res.relative_residual = beta / bnorm;
  return res;
}

}  // namespace proppant
