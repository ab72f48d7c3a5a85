#pragma once
/// \file
/// `FictitiousDomain<WithoutRotation | WithRotation>`: the dissertation's resolved coupling
/// (seed 2.5.1; Shirgaonkar, MacIver & Patankar 2009; Hager et al. 2011; CFDEMcoupling's
/// cfdemSolverIB), on proppant's MAC grid.
///
/// One fluid step (the DEM has already moved the particles to t^{n+1} with the held force):
///   (i)   cover:  solid fraction f of every MAC control volume from the sphere-cell overlap
///                 (coupling/solid_fraction.hpp; (2.16) with a fractional xi);
///   (ii)  flow:   one step of the flow as if there were no particles (AB2/CN predictor and
///                 projection, cfd/incompressible_flow.hpp);
///   (iii) impose: u_c <- (1 - f) u_c + f u_rigid,c on every covered face, u_rigid = v_p
///                 (WithoutRotation, (2.18)) or v_p + omega_p x r (WithRotation, (2.12));
///   (iv)  force:  by momentum exchange. The imposition applies to the fluid the force
///                 F_imp = rho_f sum f (u_rigid - u) V / dt; the fluid inside the particle
///                 (the "fictitious domain") carries the momentum P_in = rho_f sum f u V, so
///                 the force of the outer fluid on the particle is
///                   F_h = -F_imp + (P_in^{n+1} - P_in^n) / dt,
///                 T_h the same with arm x (...) (Kempe & Froehlich 2012, J. Comput. Phys.
///                 231:3663, eq. 16-17, whose inner-fluid term keeps density ratios near 1
///                 stable). Inside the covered cells the predictor had made
///                 rho (u* - u^n)/dt = -grad p + div tau - rho div(u u), so this is (2.15)-(2.17)
///                 integrated over the covered volume with the divergence of the true stress
///                 (any rheology) and the advective flux, without evaluating nu lap u literally:
///                 hence needs_constant_viscosity = false. WithoutRotation sends no torque;
///   (v)   project: a second projection restores div u = 0 (flow.project(dt, false)).
/// Buoyancy -rho_f V_p g and lubrication are added by the solver (the fluid equation carries
/// no gravity: p is the dynamic pressure).
///
/// Measured limitation (docs/coupling.md): step (v) bends the imposed velocity back, so the
/// rigid-body constraint leaks by about sqrt(nu dt) and the drag depends on dt at fixed grid.
/// Removing it needs the imposition inside the flow's solves (the cfd-solid hook, issue 9);
/// until it is on main this scheme imposes through the public velocity fields.
/// Units: SI.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/coupling/rotation.hpp"
#include "proppant/coupling/solid_fraction.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::coupling {

struct FictitiousDomainParams {
  SolidFractionParams fraction{};  ///< overlap computation
  /// Imposition-projection passes per step, [1, 1000]: 1 is the literal scheme (impose, project
  /// once); more passes alternate the two constraints. They do not stop the leak (the flow
  /// step's diffusion into the particle remains): array drag K 1.07 / 1.67 / 1.89 with 1 / 4 /
  /// 16 passes at nu dt/a^2 = 0.21 (docs/coupling.md).
  int constraint_iterations = 1;
};

template <RotationMode Rotation>
struct FictitiousDomain final {
  using Params = FictitiousDomainParams;
  static constexpr bool needs_constant_viscosity = false;
  static constexpr std::string_view name() {
    return Rotation::rotates ? "FictitiousDomain<WithRotation>" : "FictitiousDomain<WithoutRotation>";
  }

  explicit FictitiousDomain(Params params = {}) : params_(params) {
    require_in_range("FictitiousDomain", "fraction.subdivision_levels", params_.fraction.subdivision_levels,
                     0, 8);
    require_in_range("FictitiousDomain", "constraint_iterations", params_.constraint_iterations, 1, 1000);
  }
  const Params& params() const { return params_; }

  template <class Flow>
  void fluid_step(Flow& flow, dem::ParticleSet& p, double dt) {
    if (!fraction_) {
      const auto& bc = flow.boundary();
      fraction_.emplace(flow.grid(), std::array<bool, 3>{bc.periodic(0), bc.periodic(1), bc.periodic(2)},
                        params_.fraction);
    }
    const std::size_t n = p.position.size();
    covers_.resize(n);
    const double rho = flow.params().density;
    const double vol = flow.grid().spacing(0) * flow.grid().spacing(1) * flow.grid().spacing(2);
    // A particle without a previous step (the first step, or just inserted) takes its inner
    // momentum at t^n from the field u^n over its new cover.
    first_lin_.assign(n, Vec3::Zero());
    first_ang_.assign(n, Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i) {
      fraction_->cover(p.position[i], p.radius[i], covers_[i]);  // (i)
      if (previous_inner(p.id[i])) continue;
      for (int c = 0; c < 3; ++c)
        for (const auto& e : covers_[i].at[static_cast<std::size_t>(c)]) {
          const double in = rho * e.fraction * flow.velocity(c)[e.q] * vol;
          first_lin_[i][c] += in;
          first_ang_[i] += e.arm.cross(Vec3::Unit(c) * in);
        }
    }
    flow.step(dt);  // (ii)
    f_imp_.assign(n, Vec3::Zero());
    t_imp_.assign(n, Vec3::Zero());
    for (int pass = 0; pass < params_.constraint_iterations; ++pass) {
      for (std::size_t i = 0; i < n; ++i)
        impose(flow, p, i, rho, vol);  // (iii), and the momentum it exchanges
      flow.project(dt, false);         // (v)
    }
    std::vector<std::pair<std::uint64_t, Vec3>> inner_now;
    inner_now.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {  // (iv)
      Vec3 p_in = Vec3::Zero(), l_in = Vec3::Zero();
      for (int c = 0; c < 3; ++c) {
        const auto& u = flow.velocity(c);
        for (const auto& e : covers_[i].at[static_cast<std::size_t>(c)]) {
          const double in = rho * e.fraction * u[e.q] * vol;
          p_in[c] += in;
          l_in += e.arm.cross(Vec3::Unit(c) * in);
        }
      }
      const auto prev = previous_inner(p.id[i]);
      const Vec3 lin0 = prev ? prev->first : first_lin_[i], ang0 = prev ? prev->second : first_ang_[i];
      const Vec3 force = (-f_imp_[i] + p_in - lin0) / dt, torque = (-t_imp_[i] + l_in - ang0) / dt;
      p.external_force[i] = force;
      p.external_torque[i] = Rotation::rotates ? torque : Vec3::Zero();
      inner_now.push_back({p.id[i], p_in});
      inner_ang_now_.push_back(l_in);
    }
    commit_inner(inner_now);
  }

  /// The fluid momentum inside particle `id` after the last imposition, rho_f sum f u V [kg m/s]
  /// (zero for an unknown id).
  Vec3 inner_momentum(std::uint64_t id) const {
    const auto p = previous_inner(id);
    return p ? p->first : Vec3::Zero();
  }

  /// The covers of the last step, per particle index (for observers and tests).
  const std::vector<SphereCover>& covers() const { return covers_; }

  void save(io::BinaryOut& out) const {
    out << static_cast<std::uint64_t>(inner_id_.size());
    for (std::size_t k = 0; k < inner_id_.size(); ++k) {
      out << inner_id_[k];
      for (int c = 0; c < 3; ++c) out << inner_lin_[k][c] << inner_ang_[k][c];
    }
  }
  void load(io::BinaryIn& in) {
    std::uint64_t n = 0;
    in >> n;
    inner_id_.resize(n);
    inner_lin_.resize(n);
    inner_ang_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      in >> inner_id_[k];
      for (int c = 0; c < 3; ++c) in >> inner_lin_[k][c] >> inner_ang_[k][c];
    }
  }

 private:
  template <class Flow>
  void impose(Flow& flow, const dem::ParticleSet& p, std::size_t i, double rho, double vol) {
    const Vec3 v = p.velocity[i];
    const Vec3 w = Rotation::rotates ? p.angular_velocity[i] : Vec3::Zero();
    for (int c = 0; c < 3; ++c) {
      auto& u = flow.velocity(c);
      for (const auto& e : covers_[i].at[static_cast<std::size_t>(c)]) {
        const double rigid = v[c] + w.cross(e.arm)[c];
        const double old = u[e.q];
        const double now = (1.0 - e.fraction) * old + e.fraction * rigid;
        u[e.q] = now;
        const double dm = rho * (now - old) * vol;  // momentum given to the fluid
        f_imp_[i][c] += dm;
        t_imp_[i] += e.arm.cross(Vec3::Unit(c) * dm);
      }
    }
  }

  // Inner momentum of the previous step, by particle id (sorted), so that deletions and
  // reordering between steps keep each particle's own history.
  std::optional<std::pair<Vec3, Vec3>> previous_inner(std::uint64_t id) const {
    const auto it = std::lower_bound(inner_id_.begin(), inner_id_.end(), id);
    if (it == inner_id_.end() || *it != id) return std::nullopt;
    const auto k = static_cast<std::size_t>(it - inner_id_.begin());
    return std::pair<Vec3, Vec3>{inner_lin_[k], inner_ang_[k]};
  }
  void commit_inner(const std::vector<std::pair<std::uint64_t, Vec3>>& lin) {
    std::vector<std::size_t> order(lin.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return lin[a].first < lin[b].first; });
    inner_id_.resize(lin.size());
    inner_lin_.resize(lin.size());
    inner_ang_.resize(lin.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      inner_id_[k] = lin[order[k]].first;
      inner_lin_[k] = lin[order[k]].second;
      inner_ang_[k] = inner_ang_now_[order[k]];
    }
    inner_ang_now_.clear();
  }

  Params params_;
  std::optional<SolidFraction> fraction_;
  std::vector<SphereCover> covers_;
  std::vector<std::uint64_t> inner_id_;
  std::vector<Vec3> inner_lin_, inner_ang_, inner_ang_now_, first_lin_, first_ang_, f_imp_, t_imp_;
};

}  // namespace proppant::coupling
