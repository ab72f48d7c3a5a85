#pragma once
/// \file
/// Preconditioned conjugate gradients (Hestenes & Stiefel 1952; Saad 2003, alg. 9.1) for symmetric
/// positive definite systems A x = b on any LinearOperator, with any Preconditioner (symmetric
/// positive definite as well). Shared by the flow engine (masked pressure and momentum solves)
/// and the DDM and fracture layers (symmetric elasticity blocks). Restrict a system to a mask
/// with MaskedOperator (core/solvers/masked_operator.hpp).
///
/// The outcome is returned, not thrown: a caller that needs the tolerance met calls
/// require_converged(), which throws ConvergenceError naming the caller, the residual reached
/// and the tolerance asked for. A residual that is not finite throws at once.

#include <cmath>
#include <string>
#include <string_view>

#include "proppant/core/error.hpp"
#include "proppant/core/solvers/linear_operator.hpp"
#include "proppant/core/types.hpp"

namespace proppant {

/// Conjugate-gradient controls.
struct CgParams {
  double relative_tolerance = 1e-10;  ///< stop when ||b - A x|| <= tol ||b||
  int max_iterations = 10000;         ///< operator applications
};

/// What conjugate gradients reached.
struct CgResult {
  bool converged = false;
  int iterations = 0;              ///< operator applications
  double relative_residual = 0.0;  ///< ||r|| / ||b|| at exit (recursive residual)
};

/// The work vectors of conjugate_gradient. A caller that solves large systems repeatedly keeps
/// one: four fresh vectors per solve are fresh pages, and on a 48^3 flow their page faults cost
/// more CPU time than the iterations (docs/performance.md, coupling section).
struct CgWorkspace {
  VecX r, z, p, q;
};

/// Solve A x = b with the caller's work vectors (the same arithmetic as without).
template <LinearOperator Op, Preconditioner Pre>
CgResult conjugate_gradient(const Op& A, const VecX& b, VecX& x, const CgParams& params, const Pre& M,
                            CgWorkspace& work);

/// Solve A x = b; x holds the initial guess on entry (resized to zero if its size is wrong).
template <LinearOperator Op, Preconditioner Pre = IdentityPreconditioner>
CgResult conjugate_gradient(const Op& A, const VecX& b, VecX& x, const CgParams& params = {},
                            const Pre& M = {}) {
  CgWorkspace work;
  return conjugate_gradient(A, b, x, params, M, work);
}

template <LinearOperator Op, Preconditioner Pre>
CgResult conjugate_gradient(const Op& A, const VecX& b, VecX& x, const CgParams& params, const Pre& M,
                            CgWorkspace& work) {
  require_positive("conjugate_gradient", "relative_tolerance", params.relative_tolerance);
  require_in_range("conjugate_gradient", "max_iterations", params.max_iterations, 1, 1e9);
  const Index n = A.size();
  if (x.size() != n) x = VecX::Zero(n);
  CgResult res;
  const double bnorm = b.norm();
  if (!std::isfinite(bnorm)) {
    throw ConvergenceError("conjugate_gradient: the right-hand side norm is " + std::to_string(bnorm));
  }
  if (bnorm == 0.0) {
    x.setZero();
    res.converged = true;
    return res;
  }
  VecX &r = work.r, &z = work.z, &p = work.p, &q = work.q;
  r.resize(n);
  z.resize(n);
  p.resize(n);
  q.resize(n);
  A.apply(x, q);
  r = b - q;
  double rnorm = r.norm();
  const double target = params.relative_tolerance * bnorm;
  if (rnorm <= target) {
    res.converged = true;
    res.relative_residual = rnorm / bnorm;
    return res;
  }
  M.apply_inverse(r, z);
  p = z;
  double rz = r.dot(z);
  while (res.iterations < params.max_iterations) {
    A.apply(p, q);
    ++res.iterations;
    const double pq = p.dot(q);
    if (!(pq > 0.0)) {
      throw ConvergenceError("conjugate_gradient: p.Ap = " + std::to_string(pq) + " at iteration " +
                             std::to_string(res.iterations) +
                             " (the operator or the preconditioner is not positive definite)");
    }
    const double alpha = rz / pq;
    x += alpha * p;
    r -= alpha * q;
    rnorm = r.norm();
    if (!std::isfinite(rnorm)) {
      throw ConvergenceError("conjugate_gradient: the residual became " + std::to_string(rnorm) + " after " +
                             std::to_string(res.iterations) + " iterations");
    }
    if (rnorm <= target) {
      res.converged = true;
      break;
    }
    M.apply_inverse(r, z);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  res.relative_residual = rnorm / bnorm;
  return res;
}

/// Throw ConvergenceError unless the solve met its tolerance: "<who>: conjugate gradients reached
/// a relative residual R after N iterations; tolerance T".
inline void require_converged(std::string_view who, const CgResult& r, const CgParams& params) {
  if (r.converged) return;
  std::string msg(who);
  msg += ": conjugate gradients reached a relative residual " + detail::format_value(r.relative_residual) +
         " after " + std::to_string(r.iterations) + " iterations; tolerance " +
         detail::format_value(params.relative_tolerance);
  throw ConvergenceError(msg);
}

}  // namespace proppant
