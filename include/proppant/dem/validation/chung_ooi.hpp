#pragma once
/// \file
/// The Chung & Ooi (2011) impact benchmarks run through proppant::dem::Simulation, and their
/// theoretical references (Hertz theory and the rigid-body impulse solution in the sliding
/// regime). Part of the library so that a user can verify a contact law the way tests/dem and
/// examples/02_dem_impact_benchmarks do.
///
/// Reference: Y.C. Chung, J.Y. Ooi (2011), Granular Matter 13:643-656; parameters as in
/// ../shared/reference/chung_ooi_2011_dem_benchmarks.md.

#include <algorithm>
#include <cmath>
#include <optional>

#include "proppant/dem.hpp"

namespace proppant::dem::chung_ooi {

using proppant::Vec3;
using proppant::dem::Material;

// ---- materials of the suite (E [Pa], nu, rho [kg/m^3]; e and mu set per test) -------------
inline Material material(double E, double nu, double rho, double e = 1.0, double mu = 0.0) {
  return {E, nu, rho, e, mu};
}
inline Material glass() { return material(4.8e10, 0.20, 2800); }
inline Material limestone() { return material(2.0e10, 0.25, 2500); }
inline Material aluminium_alloy() { return material(7.0e10, 0.30, 2699); }
inline Material magnesium_alloy() { return material(4.0e10, 0.35, 1800); }
inline Material aluminium_oxide() { return material(3.8e11, 0.23, 4000); }
inline Material cast_iron() { return material(1.0e11, 0.25, 7000); }
inline Material aluminium_alloy_test4() { return material(7.0e10, 0.33, 2700); }
inline Material steel() { return material(2.08e11, 0.30, 7850); }
inline Material polyethylene() { return material(1.0e9, 0.40, 1400); }
inline Material nylon() { return material(2.5e9, 0.40, 1000); }
inline Material copper() { return material(1.2e11, 0.35, 8900); }

inline Material with(Material m, double restitution, double friction) {
  m.restitution = restitution;
  m.friction = friction;
  return m;
}

/// Hertz theory of a normal impact (the reference table's formulas).
struct HertzPrediction {
  double max_overlap, max_force, contact_time;
};
inline HertzPrediction hertz_prediction(double effective_youngs, double effective_radius,
                                        double effective_mass, double normal_speed) {
  const double d = std::pow(15.0 * effective_mass * normal_speed * normal_speed /
                                (16.0 * effective_youngs * std::sqrt(effective_radius)),
                            0.4);
  const double f = 4.0 / 3.0 * effective_youngs * std::sqrt(effective_radius) * std::pow(d, 1.5);
  // t_c = 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^{5/2}); the integral is 1.4716 (2.9432/2)
  const double t = 2.9432 * d / normal_speed;
  return {d, f, t};
}

/// Body in an impact.
struct Body {
  Material material;
  double radius = 0.01;
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

/// Measured outcome of one impact.
struct ImpactResult {
  double max_overlap = 0;       ///< [m]
  double max_normal_force = 0;  ///< [N]
  double contact_time = 0;      ///< [s], zero crossings of the overlap interpolated linearly
  Vec3 velocity_a, angular_velocity_a, velocity_b, angular_velocity_b;  ///< after the impact
  double energy_before = 0, energy_after = 0;                           ///< kinetic energy [J]
  Vec3 momentum_before, momentum_after;                                 ///< [kg m/s]
  double max_tangential_velocity = 0;  ///< largest |v_y, v_z| of any body during the run [m/s] (x impacts)
};

struct RunOptions {
  proppant::dem::NormalForce normal_force = proppant::dem::NormalForce::allow_tensile;
  proppant::dem::CoulombLimit coulomb_limit = proppant::dem::CoulombLimit::liggghts;
  double steps_per_contact = 1000;  ///< t_c / dt
  proppant::dem::ContactLever contact_lever = proppant::dem::ContactLever::full_radius;
};

namespace detail {
template <class Sim>
ImpactResult run(Sim& sim, double dt, auto overlap_of, auto normal_force_of) {
  ImpactResult r;
  auto& p = sim.particles();
  r.energy_before = p.kinetic_energy();
  r.momentum_before = p.momentum();
  double prev = overlap_of();
  bool touched = false;
  double t_in = 0;
  const long long limit = 200000;
  for (long long s = 0; s < limit; ++s) {
    sim.step();
    const double ov = overlap_of();
    if (ov > 0 && prev <= 0) {
      touched = true;
      t_in = sim.time() - dt + dt * (-prev) / (ov - prev);
    }
    if (ov > 0) {
      r.max_overlap = std::max(r.max_overlap, ov);
      r.max_normal_force = std::max(r.max_normal_force, normal_force_of());
    }
    for (std::size_t i = 0; i < p.velocity.size(); ++i)
      r.max_tangential_velocity =
          std::max(r.max_tangential_velocity, std::hypot(p.velocity[i].y(), p.velocity[i].z()));
    if (touched && ov <= 0 && prev > 0) {
      r.contact_time = sim.time() - dt + dt * prev / (prev - ov) - t_in;
      for (int k = 0; k < 5; ++k) sim.step();
      break;
    }
    prev = ov;
  }
  r.velocity_a = p.velocity[0];
  r.angular_velocity_a = p.angular_velocity[0];
  if (p.size() > 1) {
    r.velocity_b = p.velocity[1];
    r.angular_velocity_b = p.angular_velocity[1];
  }
  r.energy_after = p.kinetic_energy();
  r.momentum_after = p.momentum();
  return r;
}
}  // namespace detail

/// Sphere `a` hits the rigid plane z = 0 (normal +z); velocity given with v_z < 0.
template <class Law = proppant::dem::HertzMindlin>
ImpactResult sphere_on_plane(const Body& a, RunOptions o = {}) {
  using namespace proppant::dem;
  const double vn = -a.velocity.z();
  const double mass = a.material.density * 4.0 / 3.0 * proppant::pi * std::pow(a.radius, 3);
  const PairMaterial pm = pair_material(a.material, std::nullopt);
  const auto h = hertz_prediction(pm.effective_youngs_modulus, a.radius, mass, vn);
  typename Simulation<Law>::Params sp;
  sp.time_step = h.contact_time / o.steps_per_contact;
  sp.gravity = Vec3::Zero();
  sp.max_impact_speed = std::max(vn, 1e-3);
  sp.skin = 0.2 * a.radius;
  sp.contact_lever = o.contact_lever;
  const double L = 100 * a.radius;
  Simulation<Law> sim(
      Domain(Vec3(-L, -L, -L), Vec3(L, L, L)), {a.material}, sp,
      Law(typename Law::Params{.normal_force = o.normal_force, .coulomb_limit = o.coulomb_limit}));
  ParticleSpec s;
  s.radius = a.radius;
  s.position = Vec3(0, 0, a.radius + 3.5 * vn * sp.time_step);
  s.velocity = a.velocity;
  s.angular_velocity = a.angular_velocity;
  sim.add_particle(s);
  sim.add_wall(PlaneWall(Vec3::Zero(), Vec3::UnitZ()));
  const auto& P = sim.particles();
  return detail::run(
      sim, sp.time_step, [&] { return P.radius[0] - P.position[0].z(); }, [&] { return P.force[0].z(); });
}

/// Spheres `a` (at -x) and `b` (at +x) collide along x; `b_fixed` holds b immobile.
template <class Law = proppant::dem::HertzMindlin, class MotionB = proppant::dem::Free>
ImpactResult sphere_on_sphere(const Body& a, const Body& b, RunOptions o = {}, MotionB = {}) {
  using namespace proppant::dem;
  const double vn = a.velocity.x() - b.velocity.x();
  auto mass = [](const Body& q) {
    return q.material.density * 4.0 / 3.0 * proppant::pi * std::pow(q.radius, 3);
  };
  const double inv_mb = std::is_same_v<MotionB, Fixed> ? 0.0 : 1.0 / mass(b);
  const double ms = 1.0 / (1.0 / mass(a) + inv_mb);
  const double rs = a.radius * b.radius / (a.radius + b.radius);
  const PairMaterial pm = pair_material(a.material, b.material);
  const auto h = hertz_prediction(pm.effective_youngs_modulus, rs, ms, vn);
  typename Simulation<Law>::Params sp;
  sp.time_step = h.contact_time / o.steps_per_contact;
  sp.gravity = Vec3::Zero();
  sp.max_impact_speed = std::max(vn, 1e-3);
  sp.skin = 0.2 * std::min(a.radius, b.radius);
  sp.contact_lever = o.contact_lever;
  const double L = 100 * std::max(a.radius, b.radius);
  Simulation<Law> sim(
      Domain(Vec3(-L, -L, -L), Vec3(L, L, L)), {a.material, b.material}, sp,
      Law(typename Law::Params{.normal_force = o.normal_force, .coulomb_limit = o.coulomb_limit}));
  const double gap = 3.5 * vn * sp.time_step;
  ParticleSpec sa, sb;
  sa.radius = a.radius;
  sa.position = Vec3(-a.radius - 0.5 * gap, 0, 0);
  sa.velocity = a.velocity;
  sa.angular_velocity = a.angular_velocity;
  sa.material = 0;
  sb.radius = b.radius;
  sb.position = Vec3(b.radius + 0.5 * gap, 0, 0);
  sb.velocity = b.velocity;
  sb.angular_velocity = b.angular_velocity;
  sb.material = 1;
  sim.add_particle(sa);
  sim.add_particle(sb, MotionB{});
  const auto& P = sim.particles();
  return detail::run(
      sim, sp.time_step, [&] { return P.radius[0] + P.radius[1] - (P.position[1] - P.position[0]).norm(); },
      [&] { return std::abs(P.force[0].x()); });
}

/// Normal impulses of the damped Hertz law (hertz_mindlin.hpp) in units of m* |v_n|, from an
/// independent integration of the one-dimensional impact ODE
///   m* delta'' = -(k_n delta + g delta'),  k_n = 4/3 E* sqrt(R* delta),
///   g = 2 sqrt(5/6) (-beta) sqrt(2 E* sqrt(R* delta) m*),
/// written in Hertz units (delta / delta_max, t v / delta_max), where it depends on beta(e) only.
/// Classical RK4 at 20000 steps per unit time (contact lasts ~2.9 units); `tensile` false clamps
/// the force at zero (NormalForce::clamp_at_zero). Returns the rebound restitution, the impulse
/// of the compressive part P and that of |F_n| (P + tensile part): a Coulomb bound mu |F_n| acting
/// throughout a gross-sliding impact transfers mu * abs_impulse, not mu (1 + e).
struct NormalImpulses {
  double restitution = 0, positive_impulse = 0, abs_impulse = 0;
};
inline NormalImpulses damped_hertz_impulses(double restitution, bool tensile = true) {
  const double beta = proppant::dem::restitution_beta(restitution);
  // Hertz units x = delta / delta_max, s = t v / delta_max (delta_max: elastic peak,
  // delta_max^{5/2} = 15 m* v^2 / (16 E* sqrt(R*))): x'' = -(c1 x^{3/2} + c2 x^{1/4} x'), x(0) = 0,
  // x'(0) = 1, with c1 = 4/3 * 15/16 = 5/4 and c2 = 2 sqrt(5/6) (-beta) sqrt(2 * 15/16).
  const double c1 = 1.25;
  const double c2 = 2.0 * std::sqrt(5.0 / 6.0) * (-beta) * std::sqrt(15.0 / 8.0);
  auto acc = [&](double x, double u) {
    if (x <= 0) return 0.0;
    double fn = c1 * std::pow(x, 1.5) + c2 * std::pow(x, 0.25) * u;
    if (!tensile) fn = std::max(fn, 0.0);
    return -fn;
  };
  const double h = 1.0 / 20000.0;
  double x = 0, u = 1, pos = 0, neg = 0;
  for (long long k = 0; k < 10000000; ++k) {
    const double k1x = u, k1u = acc(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = acc(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = acc(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = acc(x + h * k3x, u + h * k3u);
    const double f = -(k1u + 2 * k2u + 2 * k3u + k4u) / 6.0;  // mean force over the step
    (f >= 0 ? pos : neg) += h * f;
    const double xn = x + h * (k1x + 2 * k2x + 2 * k3x + k4x) / 6.0;
    x = xn;
    u -= h * f;
    if (x <= 0) break;  // contact over (the last partial step: an O(h) = 5e-5 error)
  }
  NormalImpulses r;
  r.restitution = -u;
  r.positive_impulse = pos;
  r.abs_impulse = pos - neg;
  return r;
}

/// Rigid-body impulse solution of a frictional impact in the gross-sliding regime
/// (Chung & Ooi 2011, sec. 2; Maw, Barber & Fawcett 1976): normal impulse
/// J_n = (1 + e) m* |v_n|, tangential impulse mu J_n opposing the initial slip of the contact
/// points. `slides` is false when that impulse would reverse the slip (then the body sticks
/// and the sliding formula does not apply). `friction_impulse` > 0 replaces the tangential
/// impulse's mu (1 + e) m*|v_n| by mu * friction_impulse * m*|v_n| (damped_hertz_impulses: the
/// default law's tensile tail adds to the Coulomb bound mu |F_n|).
struct RigidBodyOutcome {
  Vec3 velocity_a, angular_velocity_a, velocity_b, angular_velocity_b;
  bool slides = true;
};
inline RigidBodyOutcome rigid_body_sliding(const Vec3& n /* from b to a */, double e, double mu,
                                           double ma_inv, double ia_inv, double ra, const Vec3& va,
                                           const Vec3& wa, double mb_inv, double ib_inv, double rb,
                                           const Vec3& vb, const Vec3& wb, double friction_impulse = 0) {
  RigidBodyOutcome out;
  const Vec3 vr = va - vb;
  const double vn = vr.dot(n);  // < 0
  const Vec3 vc = vr - (ra * wa + rb * wb).cross(n);
  const Vec3 slip = vc - vc.dot(n) * n;
  const double m_eff = 1.0 / (ma_inv + mb_inv);
  const double jn = -(1.0 + e) * m_eff * vn;
  Vec3 t = Vec3::Zero();
  if (slip.norm() > 0) t = slip / slip.norm();
  const double jt = friction_impulse > 0 ? mu * friction_impulse * m_eff * -vn : mu * jn;
  // slip change from the friction impulse: jt (1/m_a + 1/m_b + r_a^2/I_a + r_b^2/I_b)
  out.slides = jt * (ma_inv + mb_inv + ra * ra * ia_inv + rb * rb * ib_inv) <= slip.norm();
  const Vec3 J = jn * n - jt * t;  // impulse on a
  out.velocity_a = va + ma_inv * J;
  out.velocity_b = vb - mb_inv * J;
  // torque on a: (-ra n) x J ; on b: (rb n) x (-J)
  out.angular_velocity_a = wa + ia_inv * (-ra * n).cross(J);
  out.angular_velocity_b = wb + ib_inv * (rb * n).cross(-J);
  return out;
}

inline double sphere_mass(const Body& b) {
  return b.material.density * 4.0 / 3.0 * proppant::pi * b.radius * b.radius * b.radius;
}
inline double sphere_inv_inertia(const Body& b) { return 1.0 / (0.4 * sphere_mass(b) * b.radius * b.radius); }

}  // namespace proppant::dem::chung_ooi
