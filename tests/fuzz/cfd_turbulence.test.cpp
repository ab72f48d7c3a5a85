// Fuzz: invalid k-epsilon parameter sets (the closure constants, the wall function, the initial
// and inflow values, the sub-step cap) are rejected with a proppant::Error naming the parameter.
#include "param_fuzz.hpp"
#include "proppant/cfd/turbulence/channel.hpp"
#include "proppant/cfd/turbulence/k_epsilon.hpp"
#include "proppant/cfd/turbulence/launder_sharma.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant::cfd;

TEST_CASE("Fuzz: invalid KEpsilon parameters are rejected, naming the parameter", "[fuzz][cfd][turbulence]") {
  using P = KEpsilon::Params;
  ParamFuzz<P> fuzz("KEpsilon", {});
  fuzz.positive("c_mu", &P::c_mu)
      .positive("c1", &P::c1)
      .positive("c2", &P::c2)
      .positive("sigma_k", &P::sigma_k)
      .positive("sigma_epsilon", &P::sigma_epsilon)
      .positive("von_karman_constant", &P::von_karman_constant)
      .positive("log_law_intercept", &P::log_law_intercept)
      .positive("initial_k", &P::initial_k)
      .positive("initial_dissipation", &P::initial_dissipation)
      .invalid_values("inflow_intensity", &P::inflow_intensity, {0.0, -0.1, 1.0 + 1e-9, 1e300, -1e300})
      .non_negative("inflow_length_scale", &P::inflow_length_scale)
      .positive("max_substeps", &P::max_substeps);
  fuzz.run([](const P& p) { (void)KEpsilon(p); });
}

TEST_CASE("Fuzz: invalid turbulent channel cases are rejected, naming the parameter",
          "[fuzz][cfd][turbulence]") {
  using C = TurbulentChannelCase;
  C valid;
  valid.cells_across = 4;  // the valid set runs: keep it small
  valid.cells_along = 1;
  valid.end_time = 0.1;
  ParamFuzz<C> fuzz("run_turbulent_channel", valid);
  fuzz.positive("friction_reynolds", &C::friction_reynolds)
      .positive("bulk_velocity", &C::bulk_velocity)
      .invalid_values("cells_across", &C::cells_across, {0, 1, 3, 7, -2})
      .positive("cells_along", &C::cells_along)
      .positive("length_along", &C::length_along)
      .positive("end_time", &C::end_time)
      .positive("max_time_step", &C::max_time_step)
      .non_negative("steady_tolerance", &C::steady_tolerance);
  fuzz.run([](const C& c) { (void)run_turbulent_channel(c); });
}

TEST_CASE("Fuzz: invalid LaunderSharmaKEpsilon parameters are rejected, naming the parameter",
          "[fuzz][cfd][turbulence]") {
  using P = LaunderSharmaKEpsilon::Params;
  ParamFuzz<P> fuzz("LaunderSharmaKEpsilon", {});
  fuzz.positive("c_mu", &P::c_mu)
      .positive("c1", &P::c1)
      .positive("c2", &P::c2)
      .positive("sigma_k", &P::sigma_k)
      .positive("sigma_epsilon", &P::sigma_epsilon)
      .positive("initial_k", &P::initial_k)
      .positive("initial_dissipation", &P::initial_dissipation)
      .invalid_values("inflow_intensity", &P::inflow_intensity, {0.0, -0.1, 1.0 + 1e-9, 1e300, -1e300})
      .non_negative("inflow_length_scale", &P::inflow_length_scale)
      .positive("max_substeps", &P::max_substeps);
  fuzz.run([](const P& p) { (void)LaunderSharmaKEpsilon(p); });
}
