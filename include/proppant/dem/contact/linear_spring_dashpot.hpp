#pragma once
/// \file
/// Linear spring-dashpot contact (Cundall & Strack 1979) with restitution-based damping and the
/// same Coulomb-limited tangential history as HertzMindlin (Params::coulomb_limit):
///   F_n = k_n delta - gamma_n v_n,   gamma_n = -2 beta sqrt(m* k_n),
///   F_t = -k_t xi - gamma_t v_t,     gamma_t = -2 beta sqrt(m* k_t),  limited by mu |F_n|,
/// beta = ln e / sqrt(ln^2 e + pi^2). For a free pair this is a damped oscillator with damping
/// ratio zeta = -beta, so the rebound restitution is exactly e (when F_n may become tensile)
/// and the contact lasts t_c = pi / sqrt(k_n/m* (1 - beta^2)).
/// Validity: any overlap small against the radius; stiffness chosen by the user.
/// Reference: Cundall & Strack (1979) Geotechnique 29:47; LIGGGHTS `normal_model_hooke`.
/// Units: k_n, k_t [N/m], SI otherwise.

#include <cmath>
#include <string_view>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/dem/contact/detail/coulomb_history.hpp"
#include "proppant/dem/material.hpp"

namespace proppant::dem {

struct LinearSpringDashpot {
  struct Params {
    double normal_stiffness = 1.0e4;                        ///< k_n [N/m], > 0
    double tangential_stiffness_ratio = 2.0 / 7.0;          ///< k_t / k_n [-], > 0 (2/7: equal n/t periods)
    NormalForce normal_force = NormalForce::allow_tensile;  ///< tensile end of contact allowed?
    CoulombLimit coulomb_limit = CoulombLimit::liggghts;    ///< how friction caps the tangential force
  };

  LinearSpringDashpot() = default;
  explicit LinearSpringDashpot(Params p) : params_(p) {
    require_positive(name(), "normal_stiffness", p.normal_stiffness);
    require_positive(name(), "tangential_stiffness_ratio", p.tangential_stiffness_ratio);
  }

  static constexpr std::string_view name() { return "LinearSpringDashpot"; }
  const Params& params() const { return params_; }

  Vec3 force(const PairMaterial& p, const ContactKinematics& k, Vec3& history, double dt) const {
    const double kn = params_.normal_stiffness;
    const double kt = kn * params_.tangential_stiffness_ratio;
    const double gn = -2.0 * p.restitution_beta * std::sqrt(k.effective_mass * kn);
    const double gt = -2.0 * p.restitution_beta * std::sqrt(k.effective_mass * kt);
    double fn = kn * k.overlap - gn * k.normal_velocity;
    if (params_.normal_force == NormalForce::clamp_at_zero && fn < 0.0) fn = 0.0;
    const Vec3 ft = detail::tangential_force_with_history(
        params_.coulomb_limit, k.normal, k.tangential_velocity, kt, gt, fn, p.friction, history, dt);
    return fn * k.normal + ft;
  }

 private:
  Params params_{};
};

}  // namespace proppant::dem
