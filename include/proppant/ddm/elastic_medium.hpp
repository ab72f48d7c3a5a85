#pragma once
/// \file
/// Homogeneous, isotropic, linear elastic, infinite medium of chapter 7 (shear modulus G,
/// Poisson ratio nu). The stresses of (7.2) scale with G / (1 - nu) (section 7.3.6).
/// Units: G [Pa], nu [-]. Valid range: G > 0, -1 < nu < 0.5 (the
/// whole range of a stable isotropic solid: bulk and shear moduli positive; auxetic rock
/// with nu < 0 included; the Kelvin solution behind (7.2) holds for all of it).

#include "proppant/core/error.hpp"

namespace proppant::ddm {

/// Elastic constants of the rock, validated at construction.
class ElasticMedium {
 public:
  /// `shear_modulus` G [Pa] > 0, `poisson_ratio` nu [-] in (-1, 0.5).
  ElasticMedium(double shear_modulus, double poisson_ratio)
      : shear_modulus_(shear_modulus), poisson_ratio_(poisson_ratio) {
    require_positive("ElasticMedium", "shear_modulus", shear_modulus);
    require_in_range("ElasticMedium", "poisson_ratio", poisson_ratio, -1.0, 0.5, Bound::open, Bound::open);
  }

  double shear_modulus() const { return shear_modulus_; }                                  ///< G [Pa]
  double poisson_ratio() const { return poisson_ratio_; }                                  ///< nu [-]
  double youngs_modulus() const { return 2.0 * shear_modulus_ * (1.0 + poisson_ratio_); }  ///< E [Pa]
  /// Plane-strain modulus E' = E / (1 - nu^2) = 2 G / (1 - nu) [Pa].
  double plane_strain_modulus() const { return 2.0 * shear_modulus_ / (1.0 - poisson_ratio_); }

 private:
  double shear_modulus_;
  double poisson_ratio_;
};

}  // namespace proppant::ddm
