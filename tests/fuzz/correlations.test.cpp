// Fuzz: invalid parameter structs of the correlations layer (AnalyticSlotModel::Params,
// VelocityDefectLaw::Params, ParticleInFluid) are rejected with a proppant::Error naming the
// parameter (tests/fuzz/param_fuzz.hpp: >= 1000 random invalid sets each).
#include <limits>

#include "param_fuzz.hpp"
#include "proppant/correlations/settling.hpp"
#include "proppant/correlations/slot_model.hpp"
#include "proppant/correlations/terminal_velocity.hpp"
#include "proppant/correlations/turbulent_slot.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant::correlations;

namespace {
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_v = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("Fuzz: invalid AnalyticSlotModel parameters are rejected, naming the parameter",
          "[fuzz][correlations][slot_model]") {
  ParamFuzz<AnalyticSlotModel::Params> fuzz("AnalyticSlotModel", {});
  fuzz.positive("flow_index", &AnalyticSlotModel::Params::flow_index);
  fuzz.run([](const AnalyticSlotModel::Params& p) {
    (void)AnalyticSlotModel{p}.average_particle_velocity(TriangularConcentration{}, 0.1, 0.2);
  });
}

TEST_CASE("Fuzz: invalid velocity-defect-law constants are rejected, naming the parameter",
          "[fuzz][correlations][turbulent_slot]") {
  ParamFuzz<VelocityDefectLaw::Params> fuzz("VelocityDefectLaw", {});
  fuzz.positive("von_karman_constant", &VelocityDefectLaw::Params::von_karman_constant)
      .invalid_values("log_law_intercept", &VelocityDefectLaw::Params::log_law_intercept,
                      {nan_v, inf_v, -inf_v});
  fuzz.run([](const VelocityDefectLaw::Params& p) { (void)turbulent_slot_profile(1.0, 0.02, 1e-6, {p}); });
  // The same struct through the member functions.
  fuzz.run([](const VelocityDefectLaw::Params& p) {
    (void)VelocityDefectLaw{p}.friction_velocity(1.0, 0.01, 1e-6);
  });
}

TEST_CASE("Fuzz: invalid particle-in-fluid sets are rejected by the settling laws, naming the parameter",
          "[fuzz][correlations][settling]") {
  ParamFuzz<ParticleInFluid> fuzz("ParticleInFluid", {});
  fuzz.positive("particle_diameter", &ParticleInFluid::particle_diameter)
      .invalid_values("particle_density", &ParticleInFluid::particle_density,
                      {1000.0, 500.0, -1.0, nan_v, inf_v})
      .positive("fluid_density", &ParticleInFluid::fluid_density)
      .positive("fluid_viscosity", &ParticleInFluid::fluid_viscosity)
      .positive("gravity", &ParticleInFluid::gravity);
  fuzz.run([](const ParticleInFluid& p) { (void)terminal_velocity(p); });
  fuzz.run([](const ParticleInFluid& p) { (void)terminal_velocity(p, SchillerNaumann{}); });
}
