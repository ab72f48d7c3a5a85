#pragma once
/// \file
/// `DirectForcing<Kernel>`: the regularised-delta immersed boundary after Uhlmann (2005,
/// J. Comput. Phys. 209:448-476), with Breugem's (2012, J. Comput. Phys. 231:4469) retracted
/// markers and the rigid-body coupling of Kempe & Froehlich (2012, J. Comput. Phys. 231:3663)
/// that integrates the fluid inside the particle (stable for density ratios near 1).
///
/// Markers: coupling/lagrangian_markers.hpp (N about one per h^2, retraction r_d = 0.3 cells,
/// volume Delta V each); kernel: coupling/delta_kernel.hpp (default Roma-Peskin-Berger 3-point).
/// The forcing enters the flow through the engine's body-force hook, in the predictor of the
/// next step, and is built by feedback: after each flow step the slip at every marker,
/// U_d - U_l with U_d = v_p + omega_p x (X_l - x_p) and U_l = sum_x u(x) delta_h(x - X_l) h^3,
/// is added to the marker's forcing (per unit mass), F_l <- F_l + gain (U_d - U_l) / dt, and the
/// forcing is spread back, f(x) = rho_f sum_l F_l delta_h(x - X_l) Delta V_l [N/m^3]. At a
/// steady state U_l = U_d exactly, whatever dt: the constraint does not leak with the step
/// (the fictitious-domain's measured failure, docs/coupling.md). This is the integral
/// ("feedback", Goldstein, Handler & Sirovich 1993) form of Uhlmann's direct forcing, with the
/// forcing lagged by one step: the engine solves the predictor internally, so the forcing of
/// the same step (Uhlmann's explicit estimate, multi-direct forcing of Luo et al. 2007 and
/// Breugem 2012) needs the flow engine's per-step forcing hook (issue 9), not on main yet.
/// The lag makes transients first order in dt; the steady state is exact.
/// Hydrodynamic force and torque (Kempe & Froehlich eq. 16-17), with the forcing the fluid felt
/// during the last step:
///   F_h = -rho_f sum_l F_l Delta V_l + d/dt (rho_f sum_cv f u V),
///   T_h = -rho_f sum_l r_l x F_l Delta V_l + d/dt (rho_f sum_cv f r x u V),
/// the inner integrals over the particle's MAC control volumes with the overlap fraction f
/// (coupling/solid_fraction.hpp), per staggered component.
/// Markers whose support reaches a wall face are switched off (Kempe & Froehlich).
/// Units: SI.

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/coupling/delta_kernel.hpp"
#include "proppant/coupling/detail/ib_stencil.hpp"
#include "proppant/coupling/lagrangian_markers.hpp"
#include "proppant/coupling/solid_fraction.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::coupling {

struct DirectForcingParams {
  double retraction = 0.3;         ///< r_d: markers at R - r_d h [cells], [0, 1] (Breugem 2012)
  double feedback_gain = 1.0;      ///< fraction of the marker slip corrected per step, (0, 2)
  SolidFractionParams fraction{};  ///< overlap for the inner-fluid integral
};

template <DeltaKernel Kernel = RomaPeskinBerger3>
struct DirectForcing final {
  using Params = DirectForcingParams;
  static constexpr bool needs_constant_viscosity = false;
  static constexpr std::string_view name() { return "DirectForcing"; }

  explicit DirectForcing(Params params = {}) : params_(params) {
    require_in_range("DirectForcing", "retraction", params_.retraction, 0.0, 1.0);
    require_in_range("DirectForcing", "feedback_gain", params_.feedback_gain, 0.0, 2.0, Bound::open,
                     Bound::open);
    require_in_range("DirectForcing", "fraction.subdivision_levels", params_.fraction.subdivision_levels, 0,
                     8);
  }
  const Params& params() const { return params_; }

  template <class Flow>
  void fluid_step(Flow& flow, dem::ParticleSet& p, double dt) {
    const auto& g = flow.grid();
    if (!fraction_) {
      const auto& bc = flow.boundary();
      periodic_ = {bc.periodic(0), bc.periodic(1), bc.periodic(2)};
      fraction_.emplace(g, periodic_, params_.fraction);
    }
    const double h = g.spacing(0), vol = h * h * h;
    const double rho = flow.params().density;
    const std::size_t n = p.position.size();
    // Forcing state per particle, carried by id.
    std::vector<State> next(n);
    for (std::size_t i = 0; i < n; ++i) {
      const State* old = find(p.id[i]);
      next[i] = old ? *old : fresh(p, i, flow, h, rho, vol);
    }
    // The force the fluid felt during this step is the one spread before it.
    std::vector<Vec3> f_felt(n), t_felt(n);
    for (std::size_t i = 0; i < n; ++i) {
      f_felt[i] = next[i].total_force;
      t_felt[i] = next[i].total_torque;
    }
    flow.step(dt);
    for (int c = 0; c < 3; ++c) flow.body_force(c).fill(0.0);
    for (std::size_t i = 0; i < n; ++i) {
      State& s = next[i];
      const MarkerShell& shell = shell_for(p.radius[i], h);
      const Vec3 x = p.position[i], v = p.velocity[i], w = p.angular_velocity[i];
      Vec3 ft = Vec3::Zero(), tt = Vec3::Zero();
      for (std::size_t l = 0; l < shell.direction.size(); ++l) {
        const Vec3 arm = shell.marker_radius * shell.direction[l];
        const Vec3 X = x + arm;
        if (!active(g, X)) continue;
        const Vec3 ud = v + w.cross(arm);
        for (int c = 0; c < 3; ++c) {
          double ul = 0.0;
          const auto& u = flow.velocity(c);
          detail::for_stencil<Kernel>(g, periodic_, c, X, [&](Index q, double wt, bool) { ul += wt * u[q]; });
          s.forcing[l][c] += params_.feedback_gain * (ud[c] - ul) / dt;
          const double fc = rho * s.forcing[l][c] * shell.marker_volume;  // force on the fluid [N]
          auto& bf = flow.body_force(c);
          detail::for_stencil<Kernel>(g, periodic_, c, X, [&](Index q, double wt, bool write) {
            if (write) bf[q] += fc * wt / vol;
          });
        }
        const Vec3 fl = rho * s.forcing[l] * shell.marker_volume;
        ft += fl;
        tt += arm.cross(fl);
      }
      s.total_force = ft;
      s.total_torque = tt;
      // Inner fluid (Kempe & Froehlich): momentum of the fluid inside the particle at t^{n+1}.
      fraction_->cover(p.position[i], p.radius[i], cover_);
      Vec3 lin = Vec3::Zero(), ang = Vec3::Zero();
      for (int c = 0; c < 3; ++c) {
        const auto& u = flow.velocity(c);
        for (const auto& e : cover_.at[static_cast<std::size_t>(c)]) {
          const double m = rho * e.fraction * u[e.q] * vol;
          lin[c] += m;
          ang += e.arm.cross(Vec3::Unit(c) * m);
        }
      }
      p.external_force[i] = -f_felt[i] + (lin - s.inner_lin) / dt;
      p.external_torque[i] = -t_felt[i] + (ang - s.inner_ang) / dt;
      s.inner_lin = lin;
      s.inner_ang = ang;
      s.id = p.id[i];
    }
    std::sort(next.begin(), next.end(), [](const State& a, const State& b) { return a.id < b.id; });
    states_ = std::move(next);
  }

  /// Largest marker slip |U_d - U_l| / max(|U_d|, scale) of the last step is not kept; this
  /// returns the forcing of particle id's markers (per unit mass, [m/s^2]) for tests.
  const std::vector<Vec3>* marker_forcing(std::uint64_t id) const {
    const State* s = find(id);
    return s ? &s->forcing : nullptr;
  }
  /// Inner-fluid momentum of particle id after the last step [kg m/s].
  Vec3 inner_momentum(std::uint64_t id) const {
    const State* s = find(id);
    return s ? s->inner_lin : Vec3::Zero();
  }

  void save(io::BinaryOut& out) const {
    out << static_cast<std::uint64_t>(states_.size());
    for (const auto& s : states_) {
      out << s.id << static_cast<std::uint64_t>(s.forcing.size());
      for (const auto& f : s.forcing) out << f[0] << f[1] << f[2];
      for (const Vec3* v : {&s.total_force, &s.total_torque, &s.inner_lin, &s.inner_ang})
        out << (*v)[0] << (*v)[1] << (*v)[2];
    }
  }
  void load(io::BinaryIn& in) {
    std::uint64_t n = 0;
    in >> n;
    states_.assign(n, State{});
    for (auto& s : states_) {
      std::uint64_t m = 0;
      in >> s.id >> m;
      s.forcing.assign(m, Vec3::Zero());
      for (auto& f : s.forcing) in >> f[0] >> f[1] >> f[2];
      for (Vec3* v : {&s.total_force, &s.total_torque, &s.inner_lin, &s.inner_ang})
        in >> (*v)[0] >> (*v)[1] >> (*v)[2];
    }
  }

 private:
  struct State {
    std::uint64_t id = 0;
    std::vector<Vec3> forcing;  // F_l per unit mass [m/s^2]
    Vec3 total_force = Vec3::Zero(), total_torque = Vec3::Zero();
    Vec3 inner_lin = Vec3::Zero(), inner_ang = Vec3::Zero();
  };

  const State* find(std::uint64_t id) const {
    const auto it = std::lower_bound(states_.begin(), states_.end(), id,
                                     [](const State& s, std::uint64_t v) { return s.id < v; });
    return (it != states_.end() && it->id == id) ? &*it : nullptr;
  }

  template <class Flow>
  State fresh(const dem::ParticleSet& p, std::size_t i, const Flow& flow, double h, double rho, double vol) {
    State s;
    s.id = p.id[i];
    s.forcing.assign(static_cast<std::size_t>(shell_for(p.radius[i], h).count()), Vec3::Zero());
    fraction_->cover(p.position[i], p.radius[i], cover_);
    for (int c = 0; c < 3; ++c)
      for (const auto& e : cover_.at[static_cast<std::size_t>(c)]) {
        const double m = rho * e.fraction * flow.velocity(c)[e.q] * vol;
        s.inner_lin[c] += m;
        s.inner_ang += e.arm.cross(Vec3::Unit(c) * m);
      }
    return s;
  }

  const MarkerShell& shell_for(double radius, double h) {
    for (const auto& [r, s] : shells_)
      if (r == radius) return s;
    shells_.emplace_back(radius, make_marker_shell(radius, h, params_.retraction));
    return shells_.back().second;
  }

  /// A marker is used unless its support reaches a wall (Kempe & Froehlich).
  bool active(const cfd::MacGrid& g, const Vec3& X) const {
    for (int a = 0; a < 3; ++a) {
      if (periodic_[static_cast<std::size_t>(a)]) continue;
      const double lo = g.origin()[a], hi = lo + g.length(a), reach = Kernel::half_width * g.spacing(a);
      if (X[a] - lo < reach || hi - X[a] < reach) return false;
    }
    return true;
  }

  Params params_;
  std::optional<SolidFraction> fraction_;
  std::array<bool, 3> periodic_{};
  std::vector<std::pair<double, MarkerShell>> shells_;
  std::vector<State> states_;
  SphereCover cover_;
};

}  // namespace proppant::coupling
