#pragma once
/// \file
/// `ResolvedSolver<Rheology, ContactLaw, Coupling, Geometry[, Turbulence]>`: the resolved CFD-DEM
/// of the dissertation (2.5), composed at compile time from four role policies and an optional
/// fifth:
///
///     using Solver = proppant::ResolvedSolver<proppant::rheology::Newtonian, proppant::dem::HertzMindlin,
///                                             proppant::coupling::FictitiousDomain<proppant::coupling::WithRotation>,
///                                             proppant::geometry::Box>;
///
/// A wrong combination fails to compile with one sentence naming the slot (solver/detail/
/// role_checks.hpp, docs/troubleshooting.md).
///
/// The turbulence slot (argument 5, a cfd::TurbulenceModel, default cfd::NoTurbulence): the
/// flow engine is cfd::IncompressibleFlow<Rheology, Turbulence>, so the eddy viscosity enters
/// the momentum solve exactly as in the engine alone (cfd/viscosity_field.hpp: eta = eta_fluid +
/// eta_t at cells and edges, k and epsilon advanced once per flow step), whichever scheme makes
/// the step. Laminar (the default) is the very flow type of the four-argument solver,
/// cfd::IncompressibleFlow<Rheology> (no eddy-viscosity pass: NoTurbulence::adds_viscosity is
/// false), and the solver's name and checkpoint kind are unchanged; a turbulent solver's name
/// ends in ", KEpsilon>" etc. Its checkpoint holds k and epsilon inside the flow section (the
/// closure's save/load, with a digest of its constants). The particles' surfaces get no wall
/// function (docs/turbulence.md, Limits); the lubrication uses the molecular viscosity.
///
/// One coupled step (2.5.1 i-v), the order in code:
///   plan     N DEM sub-steps and the fluid step dt = N dt_DEM (coupling/coupling_interval.hpp);
///   DEM      N sub-steps with the hydrodynamic force and torque held (CFDEM's couplingInterval);
///   fluid    the scheme's fluid step at the new particle positions: flow, imposition, force;
///   hand-over external force = F_h + buoyancy -rho_f V_p g + lubrication (held next step).
/// The two clocks advance by the same dt. Observers are called on the initial state and after
/// each step (as Boost.Odeint's integrate_const), with the solver as const&.
///
/// The DEM step: the configured Params::dem.time_step is the largest dt_DEM; each step sets
/// dt_DEM = dt / N (dem::Simulation::set_time_step), and the external force set by the
/// hand-over acts at both kicks of the next sub-steps (the DEM's coupling contract).
/// Checkpoint: save(file) / load(file) hold the whole coupled state (flow, DEM with its RNG,
/// the scheme's carried state, the coupled clock; solver/detail/solver_checkpoint.hpp); a
/// loaded solver continues bitwise as the saved run would have. solver/checkpoint.hpp is the
/// observer that writes one every k steps.
/// Interim, until the remaining engine hooks are on main (docs/coupling.md): lubrication is
/// evaluated once per fluid step (held over the sub-steps), not every sub-step (pairs from a
/// cell list, O(N)).
/// Units: SI.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "proppant/cfd/incompressible_flow.hpp"
#include "proppant/cfd/turbulence.hpp"
#include "proppant/core/error.hpp"
#include "proppant/coupling/coupling_interval.hpp"
#include "proppant/coupling/coupling_scheme.hpp"
#include "proppant/coupling/lubrication.hpp"
#include "proppant/dem/neighbour_list.hpp"
#include "proppant/dem/simulation.hpp"
#include "proppant/geometry/geometry.hpp"
#include "proppant/solver/detail/lubrication_pairs.hpp"
#include "proppant/solver/detail/role_checks.hpp"
#include "proppant/solver/detail/solver_checkpoint.hpp"
#include "proppant/solver/observer.hpp"

namespace proppant {

/// Runtime parameters of the coupled solver: one aggregate per engine and act.
template <class L, class C>
struct ResolvedSolverParams {
  cfd::FlowParams flow{};                       ///< flow engine (max_time_step must be finite)
  typename dem::Simulation<L>::Params dem{};    ///< DEM engine (its time_step is dt_DEM)
  typename C::Params coupling{};                ///< coupling scheme
  coupling::CouplingIntervalParams interval{};  ///< DEM sub-steps per fluid step
  coupling::LubricationParams lubrication =
      coupling::calibrated_lubrication<C>();  ///< sub-grid lubrication (on)
};

/// Reached only when a role check fails: the static_asserts say what went wrong.
template <class R, class L, class C, class G, class T = cfd::NoTurbulence>
class ResolvedSolver : solver::detail::RoleChecks<R, L, C, G, T> {};

template <rheology::Rheology R, dem::ContactLaw L, coupling::CouplingScheme C, geometry::Geometry G,
          cfd::TurbulenceModel T>
requires coupling::CouplingAccepts<C, R>
class ResolvedSolver<R, L, C, G, T> {
 public:
  using Fluid = R;
  using Law = L;
  using Coupling = C;
  using Geo = G;
  using Turbulence = T;
  /// Whether the turbulence slot holds a closure (false: laminar, the default).
  static constexpr bool turbulent = !std::is_same_v<T, cfd::NoTurbulence>;
  using Flow = cfd::IncompressibleFlow<R, T>;
  using Dem = dem::Simulation<L>;
  using Params = ResolvedSolverParams<L, C>;

  /// The composed name, e.g. "ResolvedSolver<Newtonian, HertzMindlin, FictitiousDomain<WithRotation>, Box>"
  /// (laminar) or "ResolvedSolver<Newtonian, HertzMindlin, DirectForcing, BranchedSlot, KEpsilon>".
  static std::string name() {
    std::string s = "ResolvedSolver<";
    s += R::name();
    s += ", ";
    s += L::name();
    s += ", ";
    s += C::name();
    s += ", ";
    s += G::name();
    if constexpr (turbulent) {
      s += ", ";
      s += T::name();
    }
    s += ">";
    return s;
  }

  /// `turbulence`: the closure with its parameters (its fields are allocated on the flow's grid;
  /// set their initial state with flow().turbulence().set_state(...)).
  ResolvedSolver(G geometry, R fluid, std::vector<dem::Material> materials, Params params = {}, L law = L{},
                 T turbulence = T{})
      : geometry_(std::move(geometry)),
        params_(checked(params)),
        flow_(geometry_.grid(), geometry_.boundary(), std::move(fluid), params_.flow, geometry_.solid_mask(),
              std::move(turbulence)),
        dem_(geometry_.dem_domain(), std::move(materials), params_.dem, std::move(law)),
        coupling_(params_.coupling),
        interval_(params_.interval),
        lubrication_(params_.lubrication, geometry_.grid().spacing(0)),
        walls_(geometry_.walls()),
        dem_max_step_(params_.dem.time_step) {
    for (const auto& w : walls_) dem_.add_wall(w);
    for (const auto& r : geometry_.insertion_regions()) dem_.add_insertion_region(r);
    for (const auto& c : geometry_.counters()) dem_.add_counter(c);
    if constexpr (geometry::DrivenGeometry<G>) flow_.set_drive(geometry_.drive());
  }

  // ---- access -------------------------------------------------------------------------------
  const G& geometry() const { return geometry_; }
  const Params& params() const { return params_; }
  Flow& flow() { return flow_; }
  const Flow& flow() const { return flow_; }
  Dem& dem() { return dem_; }
  const Dem& dem() const { return dem_; }
  const dem::ParticleSet& particles() const { return dem_.particles(); }
  const C& coupling() const { return coupling_; }
  /// The turbulence closure (k, epsilon fields of a transported one: kinetic_energy(), dissipation()).
  const T& turbulence() const { return flow_.turbulence(); }
  T& turbulence() { return flow_.turbulence(); }
  const coupling::Lubrication& lubrication() const { return lubrication_; }
  /// Simulated time [s] (both engines' clocks).
  double time() const { return flow_.time(); }
  /// Coupled steps taken.
  long steps() const { return steps_; }
  /// The last step's plan (dt, N, dt_DEM).
  const coupling::CouplingPlan& last_plan() const { return plan_; }
  double last_time_step() const { return plan_.fluid_step; }

  /// Add a sphere (the DEM's ParticleSpec; material index into the solver's materials).
  template <class Motion = dem::Free>
  Index add_particle(const dem::ParticleSpec& s, Motion motion = {}) {
    return dem_.add_particle(s, motion);
  }

  // ---- checkpoint (solver/detail/solver_checkpoint.hpp) -------------------------------------
  /// What a checkpoint's header names: the composed solver.
  static std::string checkpoint_kind() { return "proppant::" + name(); }
  /// Hash of the configuration (both engines', the scheme's, the interval's, the lubrication's
  /// parameters) a checkpoint must have been written with.
  std::uint64_t configuration_digest() const { return solver::detail::SolverCheckpoint::digest(*this); }
  /// Write the whole coupled state to `file` (to file.tmp, renamed into place when complete).
  void save(const std::filesystem::path& file) const { solver::detail::SolverCheckpoint::save(*this, file); }
  /// Replace the whole coupled state by `file`'s: the next step() is bitwise the step the saved
  /// run would have taken. Throws IoError (state unchanged) when the file is missing, truncated,
  /// corrupted, or was written by another composition or configuration.
  void load(const std::filesystem::path& file) { solver::detail::SolverCheckpoint::load(*this, file); }

  // ---- stepping -----------------------------------------------------------------------------
  /// One coupled step; returns the fluid step dt [s].
  double step() {
    dem_.initialise();
    auto& P = dem_.particles();
    double vmax = 0.0;
    for (const auto& v : P.velocity) vmax = std::max(vmax, v.norm());
    plan_ = interval_.plan(flow_.stable_time_step(), dem_max_step_, vmax, geometry_.grid().spacing(0));
    if (steps_ == 0) {
      // No fluid force yet: the first sub-steps still feel buoyancy (and lubrication).
      for (auto& f : P.external_force) f.setZero();
      for (auto& t : P.external_torque) t.setZero();
      hand_over(plan_.fluid_step);
    }
    dem_.set_time_step(plan_.dem_step);                // dt = N dt_DEM: one clock
    dem_.run(plan_.substeps);                          // DEM: N sub-steps, fluid force held
    coupling_.fluid_step(flow_, P, plan_.fluid_step);  // fluid: flow, imposition, force
    hand_over(plan_.fluid_step);                       // buoyancy and lubrication, for the next step
    ++steps_;
    return plan_.fluid_step;
  }

  /// Step until t_end [s], calling each observer obs(solver, t) on the initial state and after
  /// each step. The last step is not shortened (dt = N dt_DEM): the run ends at the first step
  /// at or past t_end.
  template <class... Obs>
  void run(double t_end, std::tuple<Obs...>& observers) {
    static_assert((solver::Observer<Obs, ResolvedSolver> && ...),
                  "ResolvedSolver::run: an observer must be callable as obs(const solver&, double t)");
    require_finite("ResolvedSolver::run", "t_end", t_end);
    const auto notify = [&] {
      std::apply([&](auto&... o) { (o(std::as_const(*this), time()), ...); }, observers);
    };
    notify();
    while (time() < t_end * (1.0 - 1e-14)) {
      step();
      notify();
    }
  }
  void run(double t_end) {
    std::tuple<> none;
    run(t_end, none);
  }

 private:
  static Params checked(const Params& p) {
    if (!std::isfinite(p.flow.max_time_step))
      throw_invalid("ResolvedSolver", "flow.max_time_step", p.flow.max_time_step,
                    "(0, inf) (a coupled run from rest needs an upper bound on the fluid step)");
    return p;
  }

  /// Add buoyancy and lubrication to the scheme's hydrodynamic force, and make the DEM's next
  /// first half-kick use the new external force. The lubrication force is held over the next
  /// coupling interval (about `hold` [s], the fluid step), so it is the damper integrated
  /// exactly over it (coupling/lubrication.hpp, held_*_force): stable at any c dt / m.
  void hand_over(double hold) {
    auto& P = dem_.particles();
    const std::size_t n = P.position.size();
    const double rho = flow_.params().density;
    const Vec3 g = dem_.params().gravity;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = P.radius[i];
      P.external_force[i] -= rho * (4.0 / 3.0 * pi * r * r * r) * g;
    }
    if (lubrication_.enabled()) {
      const auto& dom = dem_.domain();
      const double reach = lubrication_.cutoff_gap(
          P.radius.empty() ? 0.0 : *std::max_element(P.radius.begin(), P.radius.end()));
      solver::detail::for_lubrication_pairs(
          P.position, P.radius, dom, reach, pairs_, [&](std::size_t i, std::size_t j, const Vec3& sep) {
            const double ri = P.radius[i], rj = P.radius[j];
            const double mu = film_viscosity(P.velocity[i] - P.velocity[j], sep.norm() - ri - rj,
                                             2.0 * ri * rj / (ri + rj));
            const Vec3 f = lubrication_.held_pair_force(mu, ri, rj, sep, P.velocity[i], P.velocity[j],
                                                        P.inverse_mass[i], P.inverse_mass[j], hold);
            P.external_force[i] += f;
            P.external_force[j] -= f;
          });
      for (std::size_t i = 0; i < n; ++i)
        for (const auto& w : walls_) {
          const dem::WallTouch t =
              std::visit([&](const auto& wall) { return wall.closest(P.position[i]); }, w);
          const double gap = t.distance - P.radius[i];
          if (!(gap > 0.0) || gap >= reach) continue;
          const double mu = film_viscosity(P.velocity[i], gap, P.radius[i]);
          P.external_force[i] += lubrication_.held_wall_force(mu, P.radius[i], gap, t.normal, P.velocity[i],
                                                              P.inverse_mass[i], hold);
        }
    }
  }

  /// The lubrication film's viscosity (solver/detail/lubrication_pairs.hpp: at |v_rel| / gap).
  double film_viscosity(const Vec3& relative_velocity, double gap, double a_star) const {
    return solver::detail::film_viscosity(flow_.fluid(), relative_velocity, gap, a_star,
                                          lubrication_.params().min_gap_fraction);
  }

  friend struct solver::detail::SolverCheckpoint;

  G geometry_;
  Params params_;
  Flow flow_;
  Dem dem_;
  C coupling_;
  coupling::CouplingInterval interval_;
  coupling::Lubrication lubrication_;
  std::vector<dem::Wall> walls_;
  double dem_max_step_;  // the configured DEM step: the largest dt_DEM the plan may use
  coupling::CouplingPlan plan_{};
  long steps_ = 0;
  dem::NeighbourList pairs_;  // lubrication pairs (scratch, rebuilt each step)
};

}  // namespace proppant
