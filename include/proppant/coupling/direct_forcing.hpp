#pragma once
/// \file
/// `DirectForcing<Kernel>`: the regularised-delta immersed boundary after Uhlmann (2005,
/// J. Comput. Phys. 209:448-476), with Breugem's (2012, J. Comput. Phys. 231:4469) retracted
/// markers and the rigid-body coupling of Kempe & Froehlich (2012, J. Comput. Phys. 231:3663)
/// that integrates the fluid inside the particle (stable for density ratios near 1).
///
/// Markers: coupling/lagrangian_markers.hpp (N about one per h^2, retraction r_d = 0.3 cells,
/// volume Delta V each); kernel: coupling/delta_kernel.hpp (default Roma-Peskin-Berger 3-point).
///
/// One fluid step (the DEM has already moved the particles to t^{n+1} with the held force):
///   1. the forcing carried from the previous step, f = rho_f sum_l F_l delta_h(x - X_l) Delta V_l
///      [N/m^3], goes into the flow's body-force hook and so into the AB2/CN predictor
///      (with -grad p^{n-1/2}): the integral ("feedback") part, exact at a steady state;
///   2. N_s direct passes on u* (multi-direct forcing, Luo et al. 2007, Breugem 2012), inside
///      the step through the engine's forcing hook flow.step(dt, forcing):
///        U_l = sum_x u(x) delta_h(x - X_l) h^3 at every marker of every particle,
///        dF_l = (U_d - U_l) / dt,  U_d = v_p + omega_p x (X_l - x_p),
///        u(x) += dt sum_l dF_l delta_h(x - X_l) Delta V_l  (all particles' markers at once),
///      and F_l += dF_l is carried to the next step;
///   3. the step's only projection (the FFT Poisson solve), with the pressure update;
///   4. hydrodynamic force and torque (Kempe & Froehlich 2012 eq. 16-17), with F_l the forcing
///      the fluid felt in this step (carried + direct),
///        F_h = -rho_f sum_l F_l Delta V_l + rho_f [sum_cv f u V]^{n+1}_{n} / dt,
///        T_h = -rho_f sum_l r_l x F_l Delta V_l + rho_f [sum_cv f r x u V]^{n+1}_{n} / dt,
///      the inner integrals over the particle's MAC control volumes with the overlap fraction
///      f (coupling/solid_fraction.hpp), per staggered component, held by the DEM over the next
///      sub-steps (rho_p V_p dv/dt = F_h + (rho_p - rho_f) V_p g + contacts: the solver adds
///      the buoyancy -rho_f V_p g). The fluid inside the particle is integrated, not replaced by
///      Uhlmann's (2005) rigid-body approximation int u dV = V_p v_p (not implemented).
/// Measured (docs/coupling.md): Zick & Homsy array drag dt-independent within 0.1 % (the direct
/// passes alone leak like the fictitious domain at large nu dt/h^2; the carried part alone lags
/// two steps behind the particle and made ten Cate's rho_p/rho_f = 1.15 sphere diverge); ten
/// Cate's settling sphere stable and within 10 % of the measured peak from 5-6 cells/D when
/// dt <~ tau_p / 10 (the force is still held one step, an explicit coupling).
/// Markers whose support reaches a wall face are switched off (Kempe & Froehlich).
/// Units: SI.

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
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
  int forcing_iterations = 2;      ///< N_s multi-direct forcing passes per step, [1, 20] (Breugem 2012)
  SolidFractionParams fraction{};  ///< overlap for the inner-fluid integral
};

template <DeltaKernel Kernel = RomaPeskinBerger3>
struct DirectForcing final {
  using Params = DirectForcingParams;
  static constexpr bool needs_constant_viscosity = false;
  static constexpr std::string_view name() { return "DirectForcing"; }

  explicit DirectForcing(Params params = {}) : params_(params) {
    require_in_range("DirectForcing", "retraction", params_.retraction, 0.0, 1.0);
    require_in_range("DirectForcing", "forcing_iterations", params_.forcing_iterations, 1, 20);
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
    const double h = g.spacing(0);
    const double rho = flow.params().density;
    const std::size_t n = p.position.size();
    // Per particle, carried by id: the inner momentum at t^n (or, for a new particle, from u^n).
    // The states move from states_ into next_ (no copies; the buffers are reused step to step).
    std::vector<State>& next = next_;
    std::vector<const MarkerShell*>& shells = shell_of_;
    next.resize(n);
    shells.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      shells[i] = &shell_for(p.radius[i], h);
      State* old = find(p.id[i]);
      if (old)
        next[i] = std::move(*old);
      else
        next[i] = fresh(p, i, flow);
      if (next[i].forcing.size() != shells[i]->direction.size())
        next[i].forcing.assign(shells[i]->direction.size(), Vec3::Zero());
      next[i].delta.assign(shells[i]->direction.size(), Vec3::Zero());
    }
    // Active markers (position, target velocity), flattened over all particles.
    markers_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const MarkerShell& shell = *shells[i];
      const Vec3 x = p.position[i], v = p.velocity[i], w = p.angular_velocity[i];
      for (std::size_t l = 0; l < shell.direction.size(); ++l) {
        const Vec3 arm = shell.marker_radius * shell.direction[l];
        const Vec3 X = x + arm;
        if (!active(g, X)) continue;
        markers_.push_back({i, l, X, v + w.cross(arm), shell.marker_volume, false, 0});
      }
    }
    // Kernel weights of every marker and component, once per step for the 2 N_s + 1 sweeps:
    // compact (RegularStencils) where the support needs no wrap and meets no wall, else the
    // three general Stencils.
    sx_ = g.cells(0) + 3;
    sxy_ = sx_ * (g.cells(1) + 3);
    regular_.clear();
    stencils_.clear();
    for (auto& mk : markers_) {
      regular_.emplace_back();
      mk.regular = detail::make_regular<Kernel>(g, mk.X, sx_, sxy_, regular_.back());
      if (mk.regular) {
        mk.slot = regular_.size() - 1;
      } else {
        regular_.pop_back();
        mk.slot = stencils_.size();
        stencils_.resize(stencils_.size() + 3);
        detail::make_stencils<Kernel>(g, periodic_, mk.X, &stencils_[mk.slot]);
      }
    }
    // The forcing carried from the previous step enters the predictor as a body force (inside
    // the Crank-Nicolson solve, so that it is diffused with the flow); the N_s direct passes
    // then correct the slip left on this step's u* and are added to the carried forcing.
    for (int c = 0; c < 3; ++c) flow.body_force(c).fill(0.0);
    for (std::size_t k = 0; k < markers_.size(); ++k)
      spread_force(flow, k, rho * next[markers_[k].particle].forcing[markers_[k].index]);
    flow.step(dt, [&](Flow& f, double step) {
      slip_.assign(markers_.size(), Vec3::Zero());
      for (int m = 0; m < params_.forcing_iterations; ++m) {
        // Interpolate every marker from the current field, then spread all increments.
        for (std::size_t k = 0; k < markers_.size(); ++k) {
          const Marker& mk = markers_[k];
          for (int c = 0; c < 3; ++c) {
            const double* u = f.velocity(c).data();
            const double ul = mk.regular
                                  ? detail::interpolate3(regular_[mk.slot], c, sx_, sxy_, u)
                                  : detail::interpolate(stencils_[mk.slot + static_cast<std::size_t>(c)], u);
            slip_[k][c] = (mk.target[c] - ul) / step;
          }
        }
        for (std::size_t k = 0; k < markers_.size(); ++k) {
          const Marker& mk = markers_[k];
          next[mk.particle].delta[mk.index] += slip_[k];
          spread(f, k, step * slip_[k]);
        }
      }
    });
    for (std::size_t i = 0; i < n; ++i) {
      State& s = next[i];
      const MarkerShell& shell = *shells[i];
      Vec3 ft = Vec3::Zero(), tt = Vec3::Zero();
      for (std::size_t l = 0; l < shell.direction.size(); ++l) {
        // Force on the fluid during this step [N]: the carried forcing and the direct passes.
        const Vec3 fl = rho * (s.forcing[l] + s.delta[l]) * shell.marker_volume;
        ft += fl;
        tt += (shell.marker_radius * shell.direction[l]).cross(fl);
        s.forcing[l] += s.delta[l];
      }
      s.total_force = ft;
      s.total_torque = tt;
      // Inner fluid (Kempe & Froehlich): momentum of the fluid inside the particle at t^{n+1}.
      Vec3 lin = Vec3::Zero(), ang = Vec3::Zero();
      inner(flow, p.position[i], p.radius[i], lin, ang);
      p.external_force[i] = -ft + (lin - s.inner_lin) / dt;
      p.external_torque[i] = -tt + (ang - s.inner_ang) / dt;
      s.inner_lin = lin;
      s.inner_ang = ang;
      s.id = p.id[i];
    }
    std::sort(next.begin(), next.end(), [](const State& a, const State& b) { return a.id < b.id; });
    states_.swap(next);  // next_ keeps the moved-from states as buffers for the next step
  }

  /// The forcing F_l of particle id's markers in the last step (per unit mass, [m/s^2]).
  const std::vector<Vec3>* marker_forcing(std::uint64_t id) const {
    const State* s = find(id);
    return s ? &s->forcing : nullptr;
  }
  /// Inner-fluid momentum of particle id after the last step [kg m/s].
  Vec3 inner_momentum(std::uint64_t id) const {
    const State* s = find(id);
    return s ? s->inner_lin : Vec3::Zero();
  }

  /// Hash of the parameters (and kernel) a checkpoint's carried state belongs to.
  std::uint64_t configuration_digest() const {
    return io::digest_of(params_.retraction, params_.forcing_iterations, params_.fraction.subdivision_levels,
                         static_cast<int>(params_.fraction.method), Kernel::half_width);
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
  struct Marker {
    std::size_t particle = 0, index = 0;
    Vec3 X = Vec3::Zero(), target = Vec3::Zero();
    double volume = 0.0;
    bool regular = false;  // its stencils are regular_[slot], else stencils_[slot .. slot + 2]
    std::size_t slot = 0;
  };

  struct State {
    std::uint64_t id = 0;
    std::vector<Vec3> forcing;  // F_l per unit mass [m/s^2], carried to the next step
    std::vector<Vec3> delta;    // this step's direct corrections [m/s^2] (not saved)
    Vec3 total_force = Vec3::Zero(), total_torque = Vec3::Zero();
    Vec3 inner_lin = Vec3::Zero(), inner_ang = Vec3::Zero();
  };

  const State* find(std::uint64_t id) const {
    const auto it = std::lower_bound(states_.begin(), states_.end(), id,
                                     [](const State& s, std::uint64_t v) { return s.id < v; });
    return (it != states_.end() && it->id == id) ? &*it : nullptr;
  }
  State* find(std::uint64_t id) { return const_cast<State*>(std::as_const(*this).find(id)); }

  template <class Flow>
  State fresh(const dem::ParticleSet& p, std::size_t i, const Flow& flow) {
    State s;
    s.id = p.id[i];
    inner(flow, p.position[i], p.radius[i], s.inner_lin, s.inner_ang);
    return s;
  }

  /// Add the velocity increment du [m/s] of one marker to the field: u(x) += du delta_h Delta V.
  template <class Flow>
  void spread(Flow& f, std::size_t k, const Vec3& du) const {
    spread_into(
        f, k, du, [&](int c) -> auto& { return f.velocity(c); });
  }
  /// Add the force density of one marker's forcing fl [m/s^2 * kg/m^3] to the body force.
  template <class Flow>
  void spread_force(Flow& f, std::size_t k, const Vec3& fl) const {
    spread_into(
        f, k, fl, [&](int c) -> auto& { return f.body_force(c); });
  }
  /// Marker k's increment through its cached stencils (stencils_, built this step).
  template <class Flow, class Target>
  void spread_into(Flow& f, std::size_t k, const Vec3& du, Target&& target) const {
    const auto& g = f.grid();
    const Marker& mk = markers_[k];
    const double scale = mk.volume / (g.spacing(0) * g.spacing(1) * g.spacing(2));
    for (int c = 0; c < 3; ++c) {
      if (du[c] == 0.0) continue;
      double* u = target(c).data();
      if (mk.regular)
        detail::spread3(regular_[mk.slot], c, sx_, sxy_, du[c] * scale, u);
      else
        detail::spread(stencils_[mk.slot + static_cast<std::size_t>(c)], du[c] * scale, u);
    }
  }

  /// Momentum and angular momentum about the centre of the fluid inside a sphere [kg m/s], [kg m^2/s].
  template <class Flow>
  void inner(const Flow& flow, const Vec3& centre, double radius, Vec3& lin, Vec3& ang) {
    const double h = flow.grid().spacing(0), vol = h * h * h, rho = flow.params().density;
    fraction_->cover(centre, radius, cover_, false);
    lin.setZero();
    ang.setZero();
    for (int c = 0; c < 3; ++c) {
      const auto& u = flow.velocity(c);
      for (const auto& e : cover_.at[static_cast<std::size_t>(c)]) {
        const double m = rho * e.fraction * u[e.q] * vol;
        lin[c] += m;
        ang += e.arm.cross(Vec3::Unit(c) * m);
      }
    }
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
  std::vector<Marker> markers_;
  std::vector<detail::RegularStencils<Kernel>> regular_;  // this step's, of the regular markers
  std::vector<detail::Stencil<Kernel>> stencils_;         // this step's, 3 per other marker
  Index sx_ = 0, sxy_ = 0;                                // y and z strides of the field layout
  std::vector<Vec3> slip_;
  std::array<bool, 3> periodic_{};
  std::deque<std::pair<double, MarkerShell>> shells_;  // stable references
  std::vector<State> states_;
  std::vector<State> next_;                   // scratch of fluid_step (moved-from states)
  std::vector<const MarkerShell*> shell_of_;  // scratch of fluid_step: each particle's shell
  SphereCover cover_;
};

}  // namespace proppant::coupling
