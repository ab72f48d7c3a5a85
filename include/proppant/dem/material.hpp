#pragma once
/// \file
/// Elastic-frictional material of a DEM sphere or wall, and the effective pair properties that
/// the contact laws use.
///
/// Model: isotropic linear-elastic spheres (Hertz 1882; Mindlin & Deresiewicz 1953) as used by
/// LIGGGHTS for the dissertation's eq. (2.10); the pair properties follow Kloss et al. (2012),
/// LIGGGHTS 3.x `normal_model_hertz.h` / `tangential_model_history.h`:
///   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j,
///   1/G* = 2 (2 - nu_i)(1 + nu_i)/E_i + 2 (2 - nu_j)(1 + nu_j)/E_j,
///   1/R* = 1/R_i + 1/R_j,  1/m* = 1/m_i + 1/m_j,
/// and a rigid wall (or a fixed sphere) contributes nothing to 1/E*, 1/G* (rigid) or 1/m*.
/// The pair restitution and friction coefficients are the arithmetic means of the two materials'
/// values (LIGGGHTS takes them from a pair matrix; a single material gives its own value).
/// Validity: small overlaps (delta << R), quasi-static contact, no plasticity.
/// Units: SI (Pa, kg/m^3, dimensionless coefficients).

#include <cmath>
#include <optional>
#include <string_view>

#include "proppant/core/error.hpp"

namespace proppant::dem {

/// Material of a sphere or a deformable wall.
struct Material {
  double youngs_modulus = 5.0e6;  ///< Young's modulus E [Pa], > 0 (dissertation 6.2: 5 MPa)
  double poisson_ratio = 0.45;    ///< Poisson ratio nu [-], in [0, 0.5)
  double density = 2650.0;        ///< solid density rho [kg/m^3], > 0 (quartz sand)
  double restitution = 0.9;       ///< normal coefficient of restitution e [-], in (0, 1]
  double friction = 0.5;          ///< Coulomb (sliding) friction coefficient mu [-], >= 0

  /// Shear modulus G = E / (2 (1 + nu)) [Pa].
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }

  /// Throw InvalidParameter naming `component` when a property is out of range.
  void validate(std::string_view component = "Material") const {
    require_positive(component, "youngs_modulus", youngs_modulus);
    require_in_range(component, "poisson_ratio", poisson_ratio, 0.0, 0.5, Bound::closed, Bound::open);
    require_positive(component, "density", density);
    require_in_range(component, "restitution", restitution, 0.0, 1.0, Bound::open, Bound::closed);
    require_non_negative(component, "friction", friction);
  }
};

/// The pair properties that do not depend on the sizes of the touching bodies.
struct PairMaterial {
  double effective_youngs_modulus = 0;  ///< E* [Pa]
  double effective_shear_modulus = 0;   ///< G* [Pa]
  double restitution = 1;               ///< e [-]
  double friction = 0;                  ///< mu [-]
  /// beta = ln e / sqrt(ln^2 e + pi^2) [-], in (-1, 0]: the restitution parameter of the damped
  /// laws (Tsuji et al. 1992, LIGGGHTS); the linear oscillator's damping ratio is -beta.
  double restitution_beta = 0;
  /// sqrt(4 G*/E*) = sqrt(S_t/S_n) [-]: turns the Hertz-Mindlin normal damping into the tangential one.
  double sqrt_tangential_to_normal_stiffness = 0;
};

namespace detail {
inline double compliance_e(const Material& m) {
  return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
}
inline double compliance_g(const Material& m) {
  return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
}
}  // namespace detail

/// beta(e) = ln e / sqrt(ln^2 e + pi^2), in (-1, 0]: e = 1 gives 0 (no damping); the damping
/// ratio of the equivalent linear oscillator is -beta.
inline double restitution_beta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + 3.14159265358979323846 * 3.14159265358979323846);
}

/// Pair properties of materials a and b; `b` empty means a rigid body (wall) whose restitution
/// and friction are `a`'s.
inline PairMaterial pair_material(const Material& a, const std::optional<Material>& b) {
  PairMaterial p;
  double ce = detail::compliance_e(a);
  double cg = detail::compliance_g(a);
  p.restitution = a.restitution;
  p.friction = a.friction;
  if (b) {
    ce += detail::compliance_e(*b);
    cg += detail::compliance_g(*b);
    p.restitution = 0.5 * (a.restitution + b->restitution);
    p.friction = 0.5 * (a.friction + b->friction);
  }
  p.effective_youngs_modulus = 1.0 / ce;
  p.effective_shear_modulus = 1.0 / cg;
  p.restitution_beta = restitution_beta(p.restitution);
  p.sqrt_tangential_to_normal_stiffness =
      std::sqrt(4.0 * p.effective_shear_modulus / p.effective_youngs_modulus);
  return p;
}

/// Harmonic combination 1/(1/a + 1/b) written with inverses so that an infinite mass or radius
/// (inverse 0) of a wall or fixed body is handled: returns 1/(inv_a + inv_b).
inline double harmonic_from_inverses(double inv_a, double inv_b) { return 1.0 / (inv_a + inv_b); }

}  // namespace proppant::dem
