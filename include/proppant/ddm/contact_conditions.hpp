#pragma once
/// \file
/// Contact conditions of the non-penetration solve (section 7.3.2) on elements that may close:
/// the contact tags (frictionless, Coulomb, bonded), the solution record, and a check of the
/// complementarity conditions that any solution must meet (used by tests and examples):
///   w = -D3 >= 0,  p_c = b_3 - (A D)_3 >= 0,  w p_c = 0,
///   frictionless: shear traction b_k - (A D)_k = 0;  Coulomb: |b_k - (A D)_k| <= mu p_c.
/// Solvers: proppant/ddm/non_penetration.hpp. Units: D [m], tractions [Pa], mu [-].

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::ddm {

/// Closed elements carry normal and shear traction: D = 0 there.
struct BondedContact {
  static constexpr std::string_view name() { return "bonded"; }
  static constexpr bool shear_free_when_closed = false;
  double friction_coefficient() const { return 0.0; }
};
/// Closed elements slide without friction: only D3 = 0 there (the default).
struct FrictionlessContact {
  static constexpr std::string_view name() { return "frictionless"; }
  static constexpr bool shear_free_when_closed = true;
  double friction_coefficient() const { return 0.0; }
};
/// Closed elements obey Coulomb friction, |tau_k| <= mu p_c per in-plane axis k (pyramid).
struct CoulombContact {
  static constexpr std::string_view name() { return "Coulomb"; }
  static constexpr bool shear_free_when_closed = false;
  double mu = 0.6;  ///< friction coefficient [-], finite and >= 0
  double friction_coefficient() const {
    require_non_negative("CoulombContact", "mu", mu);
    return mu;
  }
};

/// Result of a constrained solve.
struct NonPenetrationSolution {
  VecX displacement_discontinuity;  ///< D (3N) [m], sign convention (7.1)
  std::vector<char> closed;         ///< per element: 1 if closed (w = 0)
  VecX contact_pressure;            ///< per element: p_c >= 0 on closed elements, 0 on open [Pa]
  int active_set_iterations = 0;    ///< active-set iterations (full system or LCP) + polishing solve
  int lemke_pivots = 0;             ///< pivots of Lemke's method (0 if the active set settled)

  double opening(Index element) const { return -displacement_discontinuity[3 * element + 2]; }
};

/// How far a solution is from meeting the contact conditions (all relative, 0 is exact).
struct ContactResiduals {
  double negative_opening = 0.0;   ///< max(-w) / max|w| over elements that may close
  double negative_pressure = 0.0;  ///< max(-p_c) / max|b| over elements that may close
  double complementarity = 0.0;    ///< max |w p_c| / (max|w| max|b|)
  double equilibrium = 0.0;        ///< max |b - A D| / max|b| on rows that must hold exactly
  double friction_excess = 0.0;    ///< max(|tau_k| - mu p_c, 0) / max|b| (Coulomb)
  double worst() const {
    return std::max({negative_opening, negative_pressure, complementarity, equilibrium, friction_excess});
  }
};

/// Contact residuals of D for the system A D = b (A D given as `AD`). `mu` < 0 means
/// frictionless (closed shear traction 0), mu >= 0 Coulomb, mu = inf bonded (no shear check).
inline ContactResiduals contact_residuals(const VecX& AD, const VecX& b, const std::vector<char>& may_close,
                                          const VecX& D, double mu = -1.0) {
  ContactResiduals c;
  const Index n = D.size() / 3;
  const VecX r = b - AD;
  const double bs = std::max(b.cwiseAbs().maxCoeff(), 1e-300);
  double ws = 1e-300;
  for (Index i = 0; i < n; ++i)
    if (may_close[static_cast<std::size_t>(i)]) ws = std::max(ws, std::abs(D[3 * i + 2]));
  for (Index i = 0; i < n; ++i) {
    if (!may_close[static_cast<std::size_t>(i)]) {
      c.equilibrium = std::max(c.equilibrium, r.segment<3>(3 * i).cwiseAbs().maxCoeff() / bs);
      continue;
    }
    const double w = -D[3 * i + 2], p = r[3 * i + 2];
    c.negative_opening = std::max(c.negative_opening, -w / ws);
    c.negative_pressure = std::max(c.negative_pressure, -p / bs);
    c.complementarity = std::max(c.complementarity, std::abs(w * p) / (ws * bs));
    for (Index k = 0; k < 2; ++k) {
      const double tau = r[3 * i + k];
      if (mu < 0) {
        c.equilibrium = std::max(c.equilibrium, std::abs(tau) / bs);
      } else if (std::isfinite(mu)) {
        c.friction_excess = std::max(c.friction_excess, (std::abs(tau) - mu * std::max(p, 0.0)) / bs);
      }
    }
  }
  c.negative_opening = std::max(c.negative_opening, 0.0);
  c.negative_pressure = std::max(c.negative_pressure, 0.0);
  c.friction_excess = std::max(c.friction_excess, 0.0);
  return c;
}

}  // namespace proppant::ddm
