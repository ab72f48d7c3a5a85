// Rotation (issue 11, Verification item 3): a free sphere at the centre of a simple shear spins
// at gamma_dot / 2 (Stokes: a torque-free sphere turns with half the vorticity; Happel & Brenner
// 1965). DirectForcing and FictitiousDomain<WithRotation> within 3 %; WithoutRotation imposes
// v_p only and sends no torque, so its sphere does not turn: it misses all of gamma_dot / 2.
// (The spun-sphere torque 8 pi mu a^3 omega is rotation.test.cpp.) The case is
// examples/11_resolved_verification/cases.hpp: d/W = 0.25 between walls moving at -+ gamma W / 2,
// periodic lateral period W, Re = gamma a^2 / nu = 0.016, density ratio 10 (the spin of a
// torque-free sphere does not depend on it in Stokes flow; it keeps the explicit torque
// hand-over far inside its bound dt < rho_p a^2 / (7.5 mu)), t = 0.08 = 7.7 rotational response
// times rho_p a^2 / (15 mu).
#include <catch2/catch.hpp>

#include "../../examples/11_resolved_verification/cases.hpp"

using namespace proppant;
using namespace proppant::verification;
using Catch::Matchers::WithinRel;

TEST_CASE("A free sphere in simple shear spins at gamma_dot / 2 within 3 % with direct forcing",
          "[coupling][direct-forcing][rotation]") {
  // Measured 0.9923 here (t = 0.08, dt = 2e-3); 0.9921 / 0.9924 at 8 / 12 cells per diameter
  // (t = 0.1, dt = 1e-3; example 11);
  // the 0.8 % left is the walls' and images' confinement at d/W = 0.25, not resolution.
  const ShearSpin r = free_sphere_in_shear<coupling::DirectForcing<>>(8, 0.25, 1.0, 10.0, 0.08, 2e-3);
  INFO("omega / (gamma_dot / 2) = " << r.spin_over_half_shear << ", drift " << r.lateral_drift);
  CHECK_THAT(r.spin_over_half_shear, WithinRel(1.0, 0.03));
  // No translation by symmetry; the marker spiral is not symmetric, measured 3.3e-4 gamma a.
  CHECK(r.lateral_drift < 1e-2);
}

TEST_CASE(
    "A free sphere in simple shear spins at gamma_dot / 2 within 3 % with the fictitious domain with "
    "rotation, and not at all without it",
    "[coupling][fictitious-domain][rotation]") {
  // Measured 0.9918 here (t = 0.08, dt = 2e-3); 0.9934 at t = 0.1, dt = 1e-3 (example 11).
  using With = coupling::FictitiousDomain<coupling::WithRotation>;
  using Without = coupling::FictitiousDomain<coupling::WithoutRotation>;
  const ShearSpin with = free_sphere_in_shear<With>(8, 0.25, 1.0, 10.0, 0.08, 2e-3);
  const ShearSpin without = free_sphere_in_shear<Without>(8, 0.25, 1.0, 10.0, 0.08, 2e-3);
  INFO("omega / (gamma_dot / 2): WithRotation " << with.spin_over_half_shear << ", WithoutRotation "
                                                << without.spin_over_half_shear);
  CHECK_THAT(with.spin_over_half_shear, WithinRel(1.0, 0.03));
  // The dissertation's scheme (seed 2.18) sends no hydrodynamic torque: the sphere keeps its
  // initial spin (zero) and misses the whole gamma_dot / 2 (a fluid torque 4 pi mu a^3 gamma_dot
  // on the non-rotating sphere that it never applies).
  CHECK(without.spin_over_half_shear == 0.0);
}
