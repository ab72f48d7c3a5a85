// Fuzz: invalid parameter sets of the fracture-scale proppant transport (transport parameters,
// grid, particle, slurry rheology, pumping stages) are rejected with a proppant::Error naming the
// parameter.
#include "param_fuzz.hpp"
#include "proppant/fracture/proppant/pumping_schedule.hpp"
#include "proppant/fracture/proppant/slurry_rheology.hpp"
#include "proppant/fracture/proppant/transport_models.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant;
using namespace proppant::fracture;

namespace {
const TransportGrid grid{4, 3, 1.0, 0.5};
}

TEST_CASE("Fuzz: invalid ProppantTransport parameters are rejected, naming the parameter",
          "[fuzz][fracture][proppant]") {
  ParamFuzz<TransportParams> fuzz("ProppantTransport", {});
  fuzz.in_range("max_concentration", &TransportParams::max_concentration, 0.0, 0.63)
      .invalid_values("max_concentration", &TransportParams::max_concentration, {0.0, 0.63, 0.7})
      .invalid_values("bridging_factor", &TransportParams::bridging_factor,
                      {0.999, 0.0, -3.0, std::nan(""), INFINITY, -INFINITY})
      .in_range("courant", &TransportParams::courant, 0.0, 1.0)
      .invalid_values("courant", &TransportParams::courant, {0.0})
      .positive("max_substeps", &TransportParams::max_substeps);
  fuzz.run([](const TransportParams& p) { (void)LiuSlipTransport<>(grid, p); });
}

TEST_CASE("Fuzz: an invalid particle of ProppantTransport is rejected, naming the field",
          "[fuzz][fracture][proppant]") {
  using P = correlations::ParticleInFluid;
  ParamFuzz<P> fuzz("ProppantTransport particle", {});
  fuzz.positive("particle_diameter", &P::particle_diameter)
      .positive("fluid_density", &P::fluid_density)
      .positive("fluid_viscosity", &P::fluid_viscosity)
      .positive("gravity", &P::gravity)
      .invalid_values("particle_density", &P::particle_density,
                      {1000.0, 999.0, 0.0, -1.0, std::nan(""), INFINITY});
  fuzz.run([](const P& particle) {
    TransportParams p;
    p.particle = particle;
    (void)StokesSlipTransport<Muscl<VanLeer>>(grid, p);
  });
}

TEST_CASE("Fuzz: an invalid transport grid is rejected, naming the field", "[fuzz][fracture][proppant]") {
  ParamFuzz<TransportGrid> fuzz("TransportGrid", grid);
  fuzz.positive("nx", &TransportGrid::nx)
      .positive("nz", &TransportGrid::nz)
      .positive("hx", &TransportGrid::hx)
      .positive("hz", &TransportGrid::hz);
  fuzz.run([](const TransportGrid& g) { (void)LiuTransport<>(g); });
}

TEST_CASE("Fuzz: invalid slurry rheology parameters are rejected, naming the parameter",
          "[fuzz][fracture][proppant]") {
  ParamFuzz<KeckViscosity::Params> keck("KeckViscosity", {});
  keck.in_range("saturation_concentration", &KeckViscosity::Params::saturation_concentration, 0.0, 1.0)
      .invalid_values("saturation_concentration", &KeckViscosity::Params::saturation_concentration,
                      {0.0, 1.0});
  keck.run([](const KeckViscosity::Params& p) { (void)KeckViscosity{p}; });

  ParamFuzz<KriegerDougherty::Params> kd("KriegerDougherty", {});
  kd.in_range("max_packing", &KriegerDougherty::Params::max_packing, 0.0, 1.0)
      .invalid_values("max_packing", &KriegerDougherty::Params::max_packing, {0.0, 1.0})
      .positive("intrinsic_viscosity", &KriegerDougherty::Params::intrinsic_viscosity);
  kd.run([](const KriegerDougherty::Params& p) { (void)KriegerDougherty{p}; });

  using S = KeckSlurry::Params;
  ParamFuzz<S> slurry("RelativeViscositySlurry", {});
  slurry.positive("fluid_consistency", &S::fluid_consistency)
      .positive("fluid_flow_index", &S::fluid_flow_index);
  slurry.run([](const S& p) { (void)KeckSlurry{p}; });
}

TEST_CASE("Fuzz: an invalid pumping stage is rejected, naming the field", "[fuzz][fracture][proppant]") {
  const PumpingStage valid{"ramp", StageKind::proppant, 600.0, 0.066, 0.5, 1.0};
  ParamFuzz<PumpingStage> fuzz("PumpingSchedule", valid);
  fuzz.positive("duration", &PumpingStage::duration)
      .positive("rate", &PumpingStage::rate)
      .non_negative("ppa_start", &PumpingStage::ppa_start)
      .non_negative("ppa_end", &PumpingStage::ppa_end);
  fuzz.run([](const PumpingStage& s) { (void)PumpingSchedule({s}); });
}
