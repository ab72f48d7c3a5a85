#pragma once
/// \file
/// Incompressible flow engine on the MAC grid: the fluid half of the resolved CFD-DEM
/// (dissertation 2.2, eq. 2.1-2.7).
///
/// Model (2.1)-(2.4): div u = 0,  rho (du/dt + div(u u)) = -grad p + div(eta (grad u + grad u^T)) + f,
/// eta from the rheology policy (2.5)-(2.7) plus the turbulence policy's eddy viscosity.
///
/// Discretisation. Second-order conservative central differences on the staggered grid
/// (Harlow & Welch 1965; stencils.hpp). Time: incremental pressure-correction projection (Van
/// Kan 1986; Brown, Cortez & Minion 2001) with
///   - advection div(u u) by Adams-Bashforth 2 (variable step),
///   - a shear-dependent viscosity eta^{n+1/2} from the velocity extrapolated to the mid-step
///     (viscosity_field.hpp), used by the Crank-Nicolson diffusion and by the explicit
///     transposed stress div(eta grad u^T): both centred at t^{n+1/2}, second order in time,
///   - the diffusion div(eta grad u) by Crank-Nicolson (momentum_solve.hpp: FFT where the
///     viscosity is constant and the box unmasked, conjugate gradients otherwise),
///   - open faces (Outflow, ConstantPressure): pressure-free velocity extrapolated (du/dn = 0)
///     plus the face's own pressure gradient, then corrected by the projection (ghosts.hpp),
///   - the periodic drive and flow-rate controller (drive_control.hpp),
///   - the projection with the rotational pressure update (projection.hpp; the standard
///     incremental update in a box with an open face),
///   - the adaptive step and the InstabilityError monitor (flow_monitor.hpp).
/// The face flags, trivial axes and loops are in face_layout.hpp.
///
/// The step in stages. step(dt) = predict(dt), then complete_step(dt) (flow-rate control,
/// projection, time advance, monitor). Between the two the tentative velocity u* can be changed:
/// step(dt, forcing) calls forcing(flow, dt) there, which is where an immersed-boundary forcing
/// or a velocity imposition goes, so that the one projection of the step makes the imposed
/// field divergence-free (docs/cfd.md, "Coupling hooks").
///
/// Coupling hooks: body_force(c) is a per-face force density [N/m^3] added in the predictor;
/// velocity(c) may be overwritten between the stages or after a step (then project(dt) again);
/// the solid mask fixes u = 0 in solids. Validity: laminar incompressible flow; the central
/// advection scheme needs cell Reynolds numbers rho |u| h / eta of order 10 or less. Units: SI.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <variant>

#include "proppant/cfd/advection.hpp"
#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/detail/boundary_flux_check.hpp"
#include "proppant/cfd/detail/flow_checkpoint.hpp"
#include "proppant/cfd/detail/flow_memory.hpp"
#include "proppant/cfd/detail/predictor.hpp"
#include "proppant/cfd/drive_control.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/fft_poisson.hpp"
#include "proppant/cfd/flow_monitor.hpp"
#include "proppant/cfd/flow_params.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/immersed_momentum.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/momentum_solve.hpp"
#include "proppant/cfd/parallel_loops.hpp"
#include "proppant/cfd/periodic_drive.hpp"
#include "proppant/cfd/prescribed_velocity.hpp"
#include "proppant/cfd/projection.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/cfd/solid_state.hpp"
#include "proppant/cfd/stencils.hpp"
#include "proppant/cfd/turbulence.hpp"
#include "proppant/cfd/viscosity_field.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/memory.hpp"
#include "proppant/io/checkpoint.hpp"
#include "proppant/rheology/concepts.hpp"

namespace proppant::cfd {

/// The flow engine, composed from a rheology, a turbulence and an advection policy
/// (advection.hpp: CentralAdvection, or TvdAdvection<> for high cell Reynolds numbers).
template <rheology::Rheology Fluid, TurbulenceModel Turbulence = NoTurbulence,
          AdvectionScheme Advection = CentralAdvection>
class IncompressibleFlow {
  using Viscosity = ViscosityField<Fluid, Turbulence>;
  static constexpr bool constant_viscosity_ = Viscosity::constant;

 public:
  using Params = FlowParams;

  IncompressibleFlow(const MacGrid& grid, BoxBoundary boundary, Fluid fluid, Params params = {},
                     SolidMask mask = {}, Turbulence turbulence = {})
      : grid_(detail::flow_memory_checked(grid, boundary, mask, constant_viscosity_)),
        bc_(validated(std::move(boundary))),
        params_(validated(params)),
        mask_(std::move(mask)),
        layout_(grid_, bc_, mask_),
        viscosity_(grid_, std::move(fluid), std::move(turbulence), params_.viscous_splitting),
        projection_(grid_, bc_, layout_, params_.planning,
                    CgParams{params_.pressure_tolerance, params_.pressure_max_iterations}),
        momentum_(grid_, layout_,
                  viscosity_.implicit_is_constant() && params_.direct_momentum_solve &&
                      (!layout_.masked() || params_.solid_treatment == SolidTreatment::immersed),
                  params_.planning, CgParams{params_.momentum_tolerance, params_.momentum_max_iterations}) {
    for (int c = 0; c < 3; ++c) {
      u_[c] = grid_.make_field();
      force_[c] = grid_.make_field();
      expl_old_[c] = grid_.make_field();
      expl_new_[c] = grid_.make_field();
    }
    p_ = grid_.make_field();
    rhs_ = grid_.make_field();
    ghosts().pressure(p_, false);
    ghosts().velocity_all(u_, 0.0);
    solid_.init(layout_);
    require_balanced_boundary_flux();
    set_fft_threads(1);
    projection_.set_threads(params_.threads);
  }

  // ---- access -------------------------------------------------------------------------------
  const MacGrid& grid() const { return grid_; }
  const BoxBoundary& boundary() const { return bc_; }
  const Params& params() const { return params_; }
  const Fluid& fluid() const { return viscosity_.fluid(); }
  /// The per-cell viscosity factor of a CellViscosityFactor fluid (cell-centred, default 1,
  /// > 0; viscosity_factor.hpp): set it between steps, the next step reads it.
  Field3<double>& viscosity_factor() requires Viscosity::has_factor { return viscosity_.factor(); }
  /// The turbulence policy (a transported closure's fields: k, epsilon; set_state to initialise).
  const Turbulence& turbulence() const { return viscosity_.turbulence(); }
  Turbulence& turbulence() { return viscosity_.turbulence(); }
  /// Face flags, solid cells and the loops over them.
  const FaceLayout& layout() const { return layout_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  const StepReport& last_step() const { return report_; }

  /// Velocity component c on its faces [m/s] (shared staggered layout, see mac_grid.hpp).
  Field3<double>& velocity(int c) { return u_[c]; }
  const Field3<double>& velocity(int c) const { return u_[c]; }
  /// Pressure at cell centres [Pa] (at t - dt/2 after a step).
  const Field3<double>& pressure() const { return p_; }
  /// Body-force density on the faces of component c [N/m^3] (coupling hook).
  Field3<double>& body_force(int c) { return force_[c]; }
  /// Whether face (i, j, k) of component c is a fluid unknown (not fixed by a wall or solid).
  bool is_fluid_face(int c, Index i, Index j, Index k) const {
    return layout_.flag(c, layout_.linear(i, j, k)) == FaceFlag::active;
  }
  bool is_solid_cell(Index i, Index j, Index k) const { return mask_.solid(i, j, k); }
  /// The solid mask in use.
  const SolidMask& solid_mask() const { return mask_; }

  /// Replace the solid mask between steps (static geometry set later, or a body that moves),
  /// optionally with the solid's velocity (default at rest). FFT plans, pressure, time history
  /// and controller state are kept; see solid_state.hpp for what happens on the faces and cells
  /// that change side. Throws InvalidParameter for a mask of another grid or without fluid.
  void set_solid_mask(SolidMask mask, SolidVelocity velocity = {}) {
    solid_.replace(grid_, bc_, layout_, momentum_, mask, std::move(velocity), u_, p_, expl_old_, time_,
                   params_.solid_treatment == SolidTreatment::exact);
    mask_ = std::move(mask);
  }

  /// Set the drive of a periodic slot (validated against the face conditions).
  void set_drive(PeriodicDrive drive) { drive_.set(std::move(drive), layout_); }
  /// The driving gradient -d<p>/dx [Pa/m] applied in the last step (controller output).
  const Vec3& driving_pressure_gradient() const { return drive_.gradient(); }

  /// Prescribe velocities on faces with sub-cell weights, imposed inside the Crank-Nicolson solve
  /// of every following step until replaced or cleared (prescribed_velocity.hpp); set it after
  /// any set_solid_mask. prescribed_impulse(c)[e]: the momentum rho V r [kg m/s] that entry e of
  /// component c gave the fluid in the last step's momentum solve.
  void set_prescribed_velocity(const PrescribedVelocity& pv) { prescribed_.set(layout_, pv); }
  void clear_prescribed_velocity() { prescribed_.clear(); }
  const std::vector<double>& prescribed_impulse(int c) const { return prescribed_.impulse(c); }

  /// Set velocity from a function u(x) [m/s] evaluated at face centres; solid faces stay 0.
  template <class F>
  void set_velocity(F&& f) {
    for (int c = 0; c < 3; ++c) {
      layout_.for_faces(c, true, [&](Index i, Index j, Index k, Index q) {
        const auto fl = layout_.flag(c, q);
        if (fl == FaceFlag::active || fl == FaceFlag::outflow) u_[c][q] = f(grid_.face_centre(c, i, j, k))[c];
      });
    }
    ghosts().velocity_all(u_, time_);
  }

  // ---- stepping -----------------------------------------------------------------------------
  /// The adaptive step from the Courant limit [s] (the viscous term is split so that it sets no
  /// limit, whatever the viscosity contrast: viscosity_field.hpp).
  double stable_time_step() const {
    const double rate = advective_rate(layout_, bc_, drive_, u_);
    double dt = params_.max_time_step;
    if (rate > 0.0) dt = std::min(dt, params_.cfl / rate);
    if (!std::isfinite(dt))
      throw InvalidParameter(
          "IncompressibleFlow: no finite stable time step (fluid at rest, constant viscosity); set "
          "max_time_step or call step(dt)");
    return dt;
  }

  /// One adaptive step; returns dt [s].
  double step() {
    prime_viscosity();
    const double dt = stable_time_step();
    step(dt);
    return dt;
  }

  /// One step of size dt [s].
  void step(double dt) { step(dt, NoForcing{}); }

  /// One step of size dt [s] with forcing(flow, dt) called on the tentative velocity u*, between
  /// the predictor and the projection (immersed-boundary forcing, velocity imposition).
  template <class Forcing>
  void step(double dt, Forcing&& forcing) {
    predict(dt);
    forcing(*this, dt);
    // A forcing spread over a static mask's faces (a particle next to a masked wall) would
    // otherwise stay there: the exact projection leaves those faces out, so the wall leaked.
    if constexpr (!std::is_same_v<std::decay_t<Forcing>, NoForcing>)
      if (layout_.masked()) solid_.restore(u_);
    complete_step(dt);
  }

  /// Stage 1 of a step: the tentative velocity u* from u^n (advection by AB2, Crank-Nicolson
  /// diffusion with boundary values at t + dt, body force, drive, the pressure gradient of
  /// p^{n-1/2}, open faces). time() stays t^n until complete_step(dt).
  void predict(double dt) { detail::Predictor::predict(*this, dt); }

  /// Stage 2 of a step: flow-rate control, projection (with the pressure update), time advance
  /// to t + dt and the stability check.
  void complete_step(double dt) {
    time_ += dt;
    project(dt, true);
    apply_flow_rate_control(dt);
    ++steps_;
    report_.courant = check_step(layout_, u_, dt, time_, steps_, params_.cfl_limit);
  }

  /// Advance to t_end with adaptive steps (the last one shortened to land on t_end).
  void advance_to(double t_end) {
    require_finite("IncompressibleFlow::advance_to", "t_end", t_end);
    while (time_ < t_end * (1.0 - 1e-14)) {
      prime_viscosity();
      double dt = stable_time_step();
      if (time_ + dt > t_end) dt = t_end - time_;
      step(dt);
    }
  }

  /// Make the velocity discretely divergence-free (projection with step dt [s] for the pressure
  /// scale). With update_pressure, p accumulates the potential (the time-stepping use); the
  /// coupling layer calls project(dt, false) after imposing velocities.
  void project(double dt, bool update_pressure = false) {
    require_positive("IncompressibleFlow::project", "dt", dt);
    const GhostFiller gh = ghosts();
    gh.velocity_all(u_, time_, false);  // outlet faces set by the predictor
    // Rotational correction p += phi - theta eta div u* (constant eta, no open face).
    const double corr = rotational_coefficient();
    report_.pressure_iterations = projection_.project(layout_, gh, u_, p_, dt, params_.density,
                                                      update_pressure, corr, time_, immersed());
    report_.solid_slip = projection_.slip();
    // The projected outlet velocities are the result: keep them (no re-extrapolation).
    gh.velocity_all(u_, time_, false);
  }

  /// max |div u| h_min / max |u| over fluid cells (relative discrete divergence).
  double relative_divergence() const {
    double umax = 0.0;
    for (int c = 0; c < 3; ++c) umax = std::max(umax, max_abs_interior(layout_, u_[c], c));
    return cfd::relative_divergence(layout_, u_, umax);
  }

  /// Fluid-volume mean of velocity component c over its fluid faces [m/s].
  double bulk_velocity(int c) const { return cfd::bulk_velocity(layout_, u_[c], c); }

  /// Cell-centred velocity (average of the two faces) at cell (i, j, k) [m/s].
  Vec3 cell_velocity(Index i, Index j, Index k) const {
    Vec3 v;
    const Index q = layout_.linear(i, j, k);
    for (int c = 0; c < 3; ++c) v[c] = 0.5 * (u_[c][q] + u_[c][q + layout_.offset(c)]);
    return v;
  }

  /// Pressure at cell (i, j, k) at time() [Pa]: p^{n+1/2} extrapolated linearly in time with the
  /// last increment, p^{n+1/2} + dt_n / (dt_n + dt_{n-1}) (p^{n+1/2} - p^{n-1/2}); after one step
  /// only p^{1/2}.
  double cell_pressure(Index i, Index j, Index k) const {
    return pressure_at_linear(layout_.linear(i, j, k));
  }
  /// The same at a linear cell index (ghost cells included: their ghost rule applies).
  double pressure_at_linear(Index q) const {
    if (steps_ < 2) return p_[q];
    return p_[q] + dt_old_ / (dt_old_ + dt_before_) * projection_.pressure_increment()[q];
  }

  /// The viscous force density (div tau)_c on the c-face q [N/m^3], tau = eta (grad u + grad u^T),
  /// with the discrete operators of the momentum equation and the viscosity of the last step
  /// (a constant viscosity: eta L u_c, the transposed part of a solenoidal field being zero).
  double viscous_force_density(int c, Index q) const {
    if constexpr (constant_viscosity_) {
      return stencil::diffusion(layout_, viscosity_.eta_const(), c, u_[c], q);
    } else {
      return stencil::diffusion(layout_, viscosity_.cell_field(), viscosity_.edge_fields(), c, u_[c], q) +
             stencil::transposed_stress(layout_, viscosity_.cell_field(), viscosity_.edge_fields(), u_, c, q);
    }
  }

  /// Viscosity at cell centres [Pa s] (constant for Newtonian fluids).
  double cell_viscosity(Index i, Index j, Index k) const {
    return viscosity_.at_cell(layout_.linear(i, j, k));
  }

  // ---- checkpoint (detail/flow_checkpoint.hpp) ----------------------------------------------
  static std::string checkpoint_kind() {
    return "proppant::cfd::IncompressibleFlow<" + std::string(Fluid::name()) + ", " +
           std::string(Turbulence::name()) + ", " + std::string(Advection::name()) + ">";
  }
  /// Hash of the configuration (grid, face conditions, FlowParams, fluid) a checkpoint must have
  /// been written with.
  std::uint64_t configuration_digest() const { return detail::FlowCheckpoint::digest(*this); }
  /// Append the whole flow state to a checkpoint section (the coupled solver concatenates engines).
  void save(io::BinaryOut& out) const { detail::FlowCheckpoint::save(*this, out); }
  /// Replace the whole flow state by what save() wrote (same configuration): the next step is
  /// bitwise the step the saved run would have taken.
  void load(io::BinaryIn& in) { detail::FlowCheckpoint::load(*this, in); }
  /// Write the state to `file` (section "flow"; written to file.tmp and renamed into place).
  void save(const std::filesystem::path& file) const {
    io::CheckpointWriter w(file, checkpoint_kind(), configuration_digest());
    w.section("flow", [&](io::BinaryOut& s) { save(s); });
    w.commit();
  }
  /// Resume from `file`.
  void load(const std::filesystem::path& file) {
    io::CheckpointReader r(file, checkpoint_kind(), configuration_digest());
    r.section("flow", [&](io::BinaryIn& s) { load(s); });
  }

 private:
  static BoxBoundary validated(BoxBoundary bc) {
    bc.validate();
    return bc;
  }
  static Params validated(const Params& p) {
    validate(p);
    set_fft_threads(p.threads);  // for the plans the members below make; reset after construction
    return p;
  }

  friend struct detail::FlowCheckpoint;
  friend struct detail::Predictor;
  using advection_type = Advection;

  GhostFiller ghosts() const { return GhostFiller(grid_, bc_, layout_); }

  // The immersed solid treatment is in effect (a mask, and the parameter asks for it).
  bool immersed() const { return layout_.masked() && params_.solid_treatment == SolidTreatment::immersed; }
  // The box FFT solver that serves component c under the immersed treatment, or nullptr.
  FftPoissonSolver* immersed_box_solver(int c) {
    if (!immersed() || !viscosity_.implicit_is_constant() || !momentum_.box_solver(c)) return nullptr;
    if (immersed_work_.storage_size() == 0) immersed_work_ = grid_.make_field();
    return momentum_.box_solver(c);
  }
  // Rotational coefficient theta eta; 0 (standard incremental form) for a variable viscosity
  // or an open face, where it acts as an explicit viscous term (projection.hpp).
  double rotational_coefficient() const {
    bool open = false;
    for (int f = 0; f < 6; ++f) open = open || layout_.open(f / 2, f % 2);
    return constant_viscosity_ && !open ? 0.5 * viscosity_.eta_const() : 0.0;
  }
  void apply_flow_rate_control(double dt) {
    if (drive_.flow_rate() == nullptr) return;  // no controller: nothing to correct or refill
    const double corr = rotational_coefficient();
    const GhostFiller gh = ghosts();
    drive_.apply_flow_rate_control(grid_, layout_, gh, projection_, u_, p_, dt, params_.density, corr, time_,
                                   immersed());
    gh.velocity_all(u_, time_, false);
  }

  void require_balanced_boundary_flux() const { detail::require_balanced_boundary_flux(layout_, u_); }

  // The first adaptive step of a shear-dependent fluid needs eta from the initial field.
  void prime_viscosity() {
    if constexpr (!constant_viscosity_)
      if (steps_ == 0) viscosity_.update(layout_, ghosts(), u_, params_.density);
  }

  // A component along a trivial axis that is at rest, unforced and has no boundary value stays
  // exactly at rest under the scheme (no derivative along its own axis): it is skipped. Once
  // active it stays active (its AB2 history is no longer zero).
  void update_dormant() {
    for (int c = 0; c < 3; ++c) {
      bool d = layout_.trivial(c) && (steps_ == 0 || dormant_[c]) && !drive_.drives(c);
      for (int f = 0; f < 6 && d; ++f) {
        const auto& cond = bc_[static_cast<Face>(f)];
        if (std::holds_alternative<Inflow>(cond) || std::holds_alternative<VelocityOutlet>(cond)) d = false;
        if (const auto* m = std::get_if<MovingWall>(&cond)) d = d && m->velocity[c] == 0.0;
      }
      if (d) {
        layout_.for_faces(c, false, [&](Index, Index, Index, Index q) {
          if (u_[c][q] != 0.0 || force_[c][q] != 0.0) d = false;
        });
      }
      dormant_[c] = d;
    }
  }

  MacGrid grid_;
  BoxBoundary bc_;
  Params params_;
  SolidMask mask_;
  FaceLayout layout_;
  Viscosity viscosity_;
  Projection projection_;
  MomentumSolver momentum_;
  DriveControl drive_;
  VelocityField u_, force_, expl_old_, expl_new_;
  Field3<double> p_, rhs_, immersed_work_;
  SolidState solid_;
  PrescribedSolve prescribed_;
  std::array<bool, 3> dormant_{};
  double time_ = 0.0;
  long steps_ = 0;
  double dt_old_ = 0.0;     // the last step dt_n
  double dt_before_ = 0.0;  // the step before it, dt_{n-1}
  bool has_old_ = false;
  StepReport report_;
};

}  // namespace proppant::cfd
