#pragma once
/// \file
/// `FictitiousDomain<WithoutRotation | WithRotation>`: the dissertation's resolved coupling
/// (seed 2.5.1; Shirgaonkar, MacIver & Patankar 2009; Hager et al. 2011; CFDEMcoupling's
/// cfdemSolverIB), on proppant's MAC grid.
///
/// One fluid step (the DEM has already moved the particles to t^{n+1} with the held force):
///   (i)   cover:  solid fraction f of every MAC control volume from the sphere-cell overlap
///                 (coupling/solid_fraction.hpp; (2.16) with a fractional xi);
///   (ii)  flow and impose (default, Imposition::in_solve): one step of the flow with the
///                 rigid-body velocity u_rigid = v_p (WithoutRotation, (2.18)) or
///                 v_p + omega_p x r (WithRotation, (2.12)) prescribed INSIDE the implicit
///                 momentum solve (cfd/prescribed_velocity.hpp), then the projection. With
///                 FdWeighting::interface_stencil (the default; coupling/detail/fd_stencil.hpp):
///                 faces inside the sphere fixed at u_rigid, fluid faces next to them penalised by
///                 kappa mu / h^2 (u - u_rigid) with kappa from their distance to the surface, so
///                 that a near-wall linear profile is held exactly (second order; no 1/dt in the
///                 steady balance). FdWeighting::covered_fraction is cfdemSolverIB's blend
///                 u = (1 - f) u_fluid + f u_rigid on every covered face (first order: the
///                 represented sphere is smaller by O(h)). The engine returns the momentum each
///                 prescribed face received, rho V ((I - beta D) u - rhs): F_imp dt.
///                 Imposition::after_step is the literal order kept for comparison: a flow step
///                 as if there were no particles, then u_c <- (1 - f) u_c + f u_rigid,c on the
///                 covered faces, F_imp = rho_f sum f (u_rigid - u) V / dt, and a second
///                 projection (flow.project(dt, false)), repeated constraint_iterations times;
///   (iv)  force:  by momentum exchange. The fluid inside the particle (the "fictitious
///                 domain") carries the momentum P_in = rho_f sum f u V, so the force of the
///                 outer fluid on the particle is
///                   F_h = -F_imp + (P_in^{n+1} - P_in^n) / dt,
///                 T_h the same with arm x (...) (Kempe & Froehlich 2012, J. Comput. Phys.
///                 231:3663, eq. 16-17, whose inner-fluid term keeps density ratios near 1
///                 stable). Inside the covered cells the momentum equation holds with the
///                 imposition's force, so this is (2.15)-(2.17) integrated over the covered volume
///                 with the divergence of the true stress (any rheology) and the advective flux,
///                 without evaluating nu lap u literally: hence needs_constant_viscosity = false.
///                 WithoutRotation sends no torque.
/// Buoyancy -rho_f V_p g and lubrication are added by the solver (the fluid equation carries
/// no gravity: p is the dynamic pressure).
///
/// Measured (docs/coupling.md): the after_step order leaks by about sqrt(nu dt) (array drag
/// K = 1.07 against Zick & Homsy's 4.29 at nu dt/a^2 = 0.21); in_solve with the interface
/// stencil gives K within 0.8 % at 16 cells/D (order ~2, dt spread 0.06 %), the covered-fraction
/// blend -8.5 % at 15 cells/D (first order).
/// Units: SI.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "proppant/cfd/prescribed_velocity.hpp"
#include "proppant/core/types.hpp"
#include "proppant/coupling/detail/fd_stencil.hpp"
#include "proppant/coupling/rotation.hpp"
#include "proppant/coupling/solid_fraction.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::coupling {

/// Where the rigid-body velocity is imposed (see the file comment).
enum class Imposition { in_solve, after_step };

/// How the faces near the surface are weighted inside the solve (Imposition::in_solve only).
///   - interface_stencil (default): faces inside the sphere fixed, fluid faces next to them
///     penalised from their signed distance to the surface (coupling/detail/fd_stencil.hpp): a
///     linear near-wall profile held exactly, steady state free of dt (second order);
///   - covered_fraction: the covered fraction f as the blend weight u = (1 - f) u_row + f u_rigid
///     (cfdemSolverIB's imposition; the represented sphere is smaller by O(h): first order).
enum class FdWeighting { covered_fraction, interface_stencil };

struct FictitiousDomainParams {
  SolidFractionParams fraction{};  ///< overlap computation
  /// in_solve (default): inside the flow's implicit momentum solve; after_step: the literal
  /// impose-after-the-step order (leaks; kept to measure the difference).
  Imposition imposition = Imposition::in_solve;
  /// in_solve only. interface_stencil (default) is second order in the Stokes checks (array drag
  /// -0.77 % at 16 cells/D; docs/coupling.md); covered_fraction is cfdemSolverIB's first-order
  /// blend (-8.5 %), kept for comparison. The overlaps once seen with touching spheres came from
  /// the explicitly held lubrication force, not from the weighting (docs/coupling.md, "touching
  /// particles"; fixed in coupling/lubrication.hpp).
  FdWeighting weighting = FdWeighting::interface_stencil;
  /// after_step only: imposition-projection passes per step, [1, 1000]. They do not stop the
  /// leak: array drag K 1.07 / 1.67 / 1.89 with 1 / 4 / 16 passes at nu dt/a^2 = 0.21
  /// (docs/coupling.md).
  int constraint_iterations = 1;
  /// in_solve only: the momentum solve's preconditioner, Jacobi or, where beta eta / h_min^2
  /// exceeds this, the box FFT solve (cfd::PrescribedVelocity::fft_preconditioner_above; the
  /// answer agrees to the solver tolerance). Measured on one sphere at 16 cells/D: fewer
  /// iterations, more CPU time at every viscous number tried (docs/performance.md), hence off
  /// (infinity) by default. [0, inf].
  double fft_preconditioner_above = std::numeric_limits<double>::infinity();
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
    if (!(params_.fft_preconditioner_above >= 0.0))
      throw_invalid("FictitiousDomain", "fft_preconditioner_above", params_.fft_preconditioner_above,
                    "[0, inf]");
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
      fraction_->cover(p.position[i], p.radius[i], covers_[i], false);  // (i), velocity locations only
      if (previous_inner(p.id[i])) continue;
      for (int c = 0; c < 3; ++c)
        for (const auto& e : covers_[i].at[static_cast<std::size_t>(c)]) {
          const double in = rho * e.fraction * flow.velocity(c)[e.q] * vol;
          first_lin_[i][c] += in;
          first_ang_[i] += e.arm.cross(Vec3::Unit(c) * in);
        }
    }
    f_imp_.assign(n, Vec3::Zero());
    t_imp_.assign(n, Vec3::Zero());
    if (params_.imposition == Imposition::in_solve) {
      step_imposed_in_solve(flow, p, dt);  // (ii)-(iii)
    } else {
      flow.step(dt);  // (ii)
      for (int pass = 0; pass < params_.constraint_iterations; ++pass) {
        for (std::size_t i = 0; i < n; ++i)
          impose(flow, p, i, rho, vol);  // (iii), and the momentum it exchanges
        flow.project(dt, false);
      }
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

  /// The covers of the last step, per particle index (for observers and tests): the three
  /// velocity locations (the cell-centre list is left empty: the scheme does not use it).
  const std::vector<SphereCover>& covers() const { return covers_; }

  /// Hash of the parameters a checkpoint's carried state belongs to.
  std::uint64_t configuration_digest() const {
    return io::digest_of(params_.fraction.subdivision_levels, static_cast<int>(params_.fraction.method),
                         static_cast<int>(params_.imposition), params_.constraint_iterations,
                         static_cast<int>(params_.weighting));
  }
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
  // The weight handed to the engine. A control volume wholly inside the sphere comes out of the
  // overlap sum at 1 - O(1e-16), not 1; as a penalty kappa = f / (1 - f) ~ 1e15 it made the
  // engine's right-hand side kappa u_rigid dominate the CG stopping test (relative to ||b||),
  // so that with u_rigid != 0 (a moving or towed sphere) the fluid rows were solved to about
  // 1e15 x 1e-12 of the rigid velocity: the lab-frame drag then depended on dt and creeped
  // (docs/coupling.md, "dt dependence"). Within snap_tolerance of 1 the face is fixed.
  static double imposition_weight(double f) {
    constexpr double snap_tolerance = 1e-9;
    return f >= 1.0 - snap_tolerance ? 1.0 : std::max(f, 1e-300);
  }

  static double rigid_velocity(const dem::ParticleSet& p, std::size_t i, int c, const Vec3& arm) {
    const Vec3 w = Rotation::rotates ? p.angular_velocity[i] : Vec3::Zero();
    return p.velocity[i][c] + w.cross(arm)[c];
  }

  // One flow step with every covered face prescribed inside the momentum solve; the impulses
  // the engine reports are the momentum each face's imposition gave the fluid.
  template <class Flow>
  void step_imposed_in_solve(Flow& flow, const dem::ParticleSet& p, double dt) {
    prescribed_.clear();
    prescribed_.fft_preconditioner_above = params_.fft_preconditioner_above;
    const std::size_t n = covers_.size();
    const bool stencil = params_.weighting == FdWeighting::interface_stencil;
    prescribed_.weighting = stencil ? cfd::PrescribedWeighting::stencil : cfd::PrescribedWeighting::blend;
    faces_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (stencil) {
        const auto& bc = flow.boundary();
        detail::stencil_faces(flow.grid(), {bc.periodic(0), bc.periodic(1), bc.periodic(2)}, p.position[i],
                              p.radius[i], faces_[i]);
      } else {
        for (int c = 0; c < 3; ++c) {
          auto& list = faces_[i][static_cast<std::size_t>(c)];
          list.clear();
          for (const auto& e : covers_[i].at[static_cast<std::size_t>(c)])
            list.push_back({e.q, imposition_weight(e.fraction), e.arm});
        }
      }
    }
    for (int c = 0; c < 3; ++c) {
      auto& handed = handed_[static_cast<std::size_t>(c)];
      handed.clear();
      if (stencil) {
        hand_stencil_faces(flow, p, c, dt);
        continue;
      }
      for (std::size_t i = 0; i < n; ++i)
        for (const auto& e : faces_[i][static_cast<std::size_t>(c)]) {
          prescribed_.add(c, e.q, e.weight, rigid_velocity(p, i, c, e.arm));
          handed.push_back({i, e.arm, 0.0});
        }
    }
    flow.set_prescribed_velocity(prescribed_);
    flow.step(dt);
    for (int c = 0; c < 3; ++c) {
      const std::vector<double>& imp = flow.prescribed_impulse(c);
      const auto& handed = handed_[static_cast<std::size_t>(c)];
      for (std::size_t k = 0; k < handed.size(); ++k) {
        const double dm = imp[k] + handed[k].exchange;
        f_imp_[handed[k].body][c] += dm;
        t_imp_[handed[k].body] += handed[k].arm.cross(Vec3::Unit(c) * dm);
      }
    }
    flow.clear_prescribed_velocity();
  }

  // The interface-stencil entries of component c, merged per face over the bodies
  // (coupling/detail/fd_stencil.hpp; docs/coupling.md, "touching particles"). A face one body
  // fixes (inside it) is solid: the penalties other bodies put on it are dropped (they correct a
  // fluid row that is not there), and two bodies fixing one face (an overlap) hold it at their
  // mean velocity. A fluid face penalised by several bodies carries the sum of their penalties,
  // sum_e kappa_e (u - u_e) = K (u - u_bar), K = sum kappa_e, u_bar = sum kappa_e u_e / K (the
  // engine would add the weights kappa / (1 + kappa) instead, which fixes a gap face that two
  // penalties of kappa = 1 share at the mean velocity); and each body gets its own penalty's
  // momentum s kappa_e (u_e - u), not the engine's share kappa_e / K of the total: the two
  // differ by s kappa_e (u_e - u_bar), which sums to zero over the bodies (pure exchange) and is
  // the squeeze resistance of the gap faces between two approaching spheres (the share alone
  // gives both 0 in a symmetric approach). s = rho V (a - 1) / 3 = V dt mu sum_b h_b^-2 / 3 is the
  // engine's stencil scale (cfd/prescribed_velocity.hpp, Crank-Nicolson beta = dt / (2 rho)),
  // with the fluid's viscosity at zero shear rate (exact for a Newtonian fluid).
  template <class Flow>
  void hand_stencil_faces(const Flow& flow, const dem::ParticleSet& p, int c, double dt) {
    const auto cc = static_cast<std::size_t>(c);
    auto& handed = handed_[cc];
    pending_.clear();
    for (std::size_t i = 0; i < faces_.size(); ++i)
      for (std::size_t k = 0; k < faces_[i][cc].size(); ++k) pending_.push_back({faces_[i][cc][k].q, i, k});
    std::sort(pending_.begin(), pending_.end(), [](const Pending& x, const Pending& y) {
      return x.q != y.q ? x.q < y.q : (x.body != y.body ? x.body < y.body : x.k < y.k);
    });
    const auto& g = flow.grid();
    double sum_ih2 = 0.0;
    for (int a = 0; a < 3; ++a) sum_ih2 += 1.0 / (g.spacing(a) * g.spacing(a));
    const double mu = flow.fluid().viscosity(0.0);
    const double scale =
        std::isfinite(mu) ? g.spacing(0) * g.spacing(1) * g.spacing(2) * dt * mu * sum_ih2 / 3.0 : 0.0;
    for (std::size_t g0 = 0; g0 < pending_.size();) {
      std::size_t g1 = g0 + 1;
      while (g1 < pending_.size() && pending_[g1].q == pending_[g0].q) ++g1;
      const auto entry = [&](std::size_t m) -> const detail::StencilFace& {
        return faces_[pending_[m].body][cc][pending_[m].k];
      };
      const auto velocity = [&](std::size_t m) {
        return rigid_velocity(p, pending_[m].body, c, entry(m).arm);
      };
      bool fixed = false;
      for (std::size_t m = g0; m < g1; ++m) fixed = fixed || entry(m).weight >= 1.0;
      if (g1 == g0 + 1 || fixed) {  // one body, or solid: fixed entries only (weight 1 each)
        for (std::size_t m = g0; m < g1; ++m) {
          if (fixed && entry(m).weight < 1.0) continue;
          prescribed_.add(c, entry(m).q, entry(m).weight, velocity(m));
          handed.push_back({pending_[m].body, entry(m).arm, 0.0});
        }
      } else {
        double big_k = 0.0, u_bar = 0.0;
        for (std::size_t m = g0; m < g1; ++m) {
          const double kappa = entry(m).weight / (1.0 - entry(m).weight);
          big_k += kappa;
          u_bar += kappa * velocity(m);
        }
        u_bar /= big_k;
        const double w_all = big_k / (1.0 + big_k);
        for (std::size_t m = g0; m < g1; ++m) {
          const double kappa = entry(m).weight / (1.0 - entry(m).weight), u_e = velocity(m);
          prescribed_.add(c, entry(m).q, std::max(w_all * kappa / big_k, 1e-300), u_e);
          handed.push_back({pending_[m].body, entry(m).arm, scale * kappa * (u_e - u_bar)});
        }
      }
      g0 = g1;
    }
  }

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
  cfd::PrescribedVelocity prescribed_;
  std::optional<SolidFraction> fraction_;
  std::vector<SphereCover> covers_;
  std::vector<std::array<std::vector<detail::StencilFace>, 3>> faces_;  // prescribed faces, per particle
  struct Handed {           // one entry handed to the engine, in the order added
    std::size_t body = 0;   // particle index
    Vec3 arm;               // face minus centre
    double exchange = 0.0;  // momentum added to the engine's share [kg m/s] (hand_stencil_faces)
  };
  struct Pending {
    Index q;
    std::size_t body, k;
  };
  std::array<std::vector<Handed>, 3> handed_;
  std::vector<Pending> pending_;
  std::vector<std::uint64_t> inner_id_;
  std::vector<Vec3> inner_lin_, inner_ang_, inner_ang_now_, first_lin_, first_ang_, f_imp_, t_imp_;
};

}  // namespace proppant::coupling
