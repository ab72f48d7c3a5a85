// Fuzz: invalid coupling-layer parameter sets are rejected with a proppant::Error naming the
// parameter (the schemes, the solid fraction, lubrication, the coupling interval, the box).
#include <limits>

#include "param_fuzz.hpp"
#include "proppant/coupling.hpp"
#include "proppant/geometry.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant;
using namespace proppant::coupling;

TEST_CASE("Fuzz: invalid SolidFraction parameters are rejected, naming the parameter", "[fuzz][coupling]") {
  const cfd::MacGrid grid({4, 4, 4}, Vec3(1, 1, 1));
  ParamFuzz<SolidFractionParams> fuzz("SolidFraction", {});
  fuzz.in_range("subdivision_levels", &SolidFractionParams::subdivision_levels, 0, 8);
  fuzz.run([&](const SolidFractionParams& p) { (void)SolidFraction(grid, {true, true, true}, p); });
}

TEST_CASE("Fuzz: invalid Lubrication parameters are rejected, naming the parameter", "[fuzz][coupling]") {
  ParamFuzz<LubricationParams> fuzz("Lubrication", {});
  fuzz.positive("cutoff_cells", &LubricationParams::cutoff_cells)
      .non_negative("cutoff_radii", &LubricationParams::cutoff_radii)
      .non_negative("resolved_offset_cells", &LubricationParams::resolved_offset_cells)
      .in_range("min_gap_fraction", &LubricationParams::min_gap_fraction, 0.0, 1.0)
      .invalid_values("min_gap_fraction", &LubricationParams::min_gap_fraction, {0.0, 1.0});
  fuzz.run([](const LubricationParams& p) { (void)Lubrication(p, 1e-4); });
}

TEST_CASE("Fuzz: invalid CouplingInterval parameters are rejected, naming the parameter",
          "[fuzz][coupling]") {
  ParamFuzz<CouplingIntervalParams> fuzz("CouplingInterval", {});
  fuzz.non_negative("fixed_substeps", &CouplingIntervalParams::fixed_substeps)
      .in_range("particle_cfl", &CouplingIntervalParams::particle_cfl, 0.0, 1.0)
      .invalid_values("particle_cfl", &CouplingIntervalParams::particle_cfl, {0.0})
      .invalid_values("max_substeps", &CouplingIntervalParams::max_substeps, {0.0, -1.0, -1000.0});
  fuzz.run([](const CouplingIntervalParams& p) { (void)CouplingInterval(p); });
}

TEST_CASE("Fuzz: invalid DirectForcing parameters are rejected, naming the parameter", "[fuzz][coupling]") {
  ParamFuzz<DirectForcingParams> fuzz("DirectForcing", {});
  fuzz.in_range("retraction", &DirectForcingParams::retraction, 0.0, 1.0)
      .in_range("forcing_iterations", &DirectForcingParams::forcing_iterations, 1.0, 20.0)
      .invalid_values("forcing_iterations", &DirectForcingParams::forcing_iterations, {0.0, -1.0, 21.0});
  fuzz.run([](const DirectForcingParams& p) { (void)DirectForcing<>(p); });
}

TEST_CASE("Fuzz: invalid FictitiousDomain parameters are rejected, naming the parameter",
          "[fuzz][coupling]") {
  ParamFuzz<FictitiousDomainParams> fuzz("FictitiousDomain", {});
  fuzz.in_range("constraint_iterations", &FictitiousDomainParams::constraint_iterations, 1, 1000);
  // >= 0, +inf (the default: never) allowed.
  fuzz.invalid_values(
      "fft_preconditioner_above", &FictitiousDomainParams::fft_preconditioner_above,
      {-1.0, -1e-300, std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()});
  fuzz.run([](const FictitiousDomainParams& p) { (void)FictitiousDomain<WithRotation>(p); });
}
