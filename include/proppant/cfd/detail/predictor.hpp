#pragma once
/// \file
/// Stage 1 of the flow engine's step (incompressible_flow.hpp): the tentative velocity u* from
/// u^n, advection by Adams-Bashforth 2, the explicit half of Crank-Nicolson, the body force,
/// the drive and the pressure gradient of p^{n-1/2} in the right-hand side, then per component
/// the implicit half (I - theta dt / rho D) u* = rhs by the solver that fits it: the prescribed-
/// velocity solve (prescribed_velocity.hpp), the immersed increment (immersed_momentum.hpp),
/// the direct FFT solve or conjugate gradients (momentum_solve.hpp); last the open faces
/// (ghosts.hpp). A friend of IncompressibleFlow, like detail/flow_checkpoint.hpp: it works on
/// the engine's private state.

#include <utility>

#include "proppant/cfd/fft_poisson.hpp"
#include "proppant/cfd/flow_params.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/immersed_momentum.hpp"
#include "proppant/cfd/parallel_loops.hpp"
#include "proppant/cfd/stencils.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"

namespace proppant::cfd::detail {

/// The predictor of IncompressibleFlow (its friend).
struct Predictor {
  /// IncompressibleFlow::predict(dt): time() stays t^n.
  template <class Flow>
  static void predict(Flow& f, double dt) {
    require_positive("IncompressibleFlow::step", "dt", dt);
    const double rho = f.params_.density;
    const double t_new = f.time_ + dt;
    const double theta = 0.5;
    f.report_ = StepReport{};
    f.report_.time_step = dt;
    const GhostFiller gh = f.ghosts();

    if (f.immersed()) f.solid_.restore(f.u_);  // the box projection left a slip on the solid faces
    gh.velocity_all(f.u_, f.time_, false);     // keep the projected outlet velocities
    f.update_dormant();
    // eta^{n+1/2} and the explicit viscous remainder at t^{n+1/2} (shear-dependent viscosity only).
    if constexpr (!Flow::constant_viscosity_)
      f.viscosity_.midstep(f.layout_, gh, f.u_, dt, f.dt_old_, f.has_old_, rho, f.dormant_);

    // Advection E^n = -div(u u), combined by AB2.
    const double r = f.has_old_ ? dt / f.dt_old_ : 0.0;
    const double w_new = f.has_old_ ? 1.0 + 0.5 * r : 1.0;
    const double w_old = f.has_old_ ? -0.5 * r : 0.0;
    // All explicit terms from u^n before any component is overwritten by its predictor.
    for (int c = 0; c < 3; ++c)
      if (!f.dormant_[c])
        typename Flow::advection_type{}.rate(f.layout_, f.u_, c, f.expl_new_[c], f.params_.threads);
    Field3<double>& rhs = f.rhs_;
    for (int c = 0; c < 3; ++c) {
      if (f.dormant_[c]) continue;  // stays exactly at rest (w of a 2D run)
      // The explicit half of Crank-Nicolson with the implicit half's du/dn = 0 on open faces.
      gh.extrapolate_open_faces(c, f.u_[c]);
      const Field3<double>& e = f.expl_new_[c];
      const double hc = f.layout_.h(c);
      const double fdrive = f.drive_.force(c);
      const Field3<double>& eold = f.expl_old_[c];
      const Field3<double>& uc = f.u_[c];
      const Field3<double>& fc = f.force_[c];
      const Index sc = f.layout_.offset(c);
      // rhs = u^n + dt [AB2(E) + (V - R)^{n+1/2} / rho - grad p / rho + f / rho] + (1 - theta) dt / rho
      // R(u^n)
      const Field3<double>* ts = Flow::constant_viscosity_ ? nullptr : &f.viscosity_.explicit_part(c);
      // The immersed solid treatment reuses R(u^n) for its residual (immersed_momentum.hpp).
      const bool prescribed = f.prescribed_.any(c);
      FftPoissonSolver* box = prescribed ? nullptr : f.immersed_box_solver(c);
      Field3<double>* dn_keep = box ? &f.immersed_work_ : nullptr;
      auto combine = [&](Index q, double dn) {
        const double gp = (f.p_[q] - f.p_[q - sc]) / hc;
        const double t = ts ? (*ts)[q] : 0.0;
        rhs[q] = uc[q] + dt * (w_new * e[q] + w_old * eold[q] + t + (fc[q] + fdrive - gp) / rho) +
                 (1.0 - theta) * dt / rho * dn;
        if (dn_keep) (*dn_keep)[q] = dn;
      };
      if (Flow::constant_viscosity_ && !f.layout_.masked()) {  // row kernels, same bits
        parallel_rows(f.layout_, c, f.params_.threads, [&](Index q0, Index n) {
          stencil::laplacian_row(f.layout_, uc, q0, n, rhs.data() + q0);
          for (Index q = q0; q < q0 + n; ++q) combine(q, f.viscosity_.eta_const() * rhs[q]);
        });
      } else {
        parallel_active(f.layout_, c, f.params_.threads,
                        [&](Index q) { combine(q, f.viscosity_.diffusion(f.layout_, c, uc, q)); });
      }
      // Crank-Nicolson: (I - theta dt / rho D) u* = rhs, boundary values at t^{n+1}.
      if (prescribed) {
        const double rho_v = rho * f.layout_.h(0) * f.layout_.h(1) * f.layout_.h(2);
        f.report_.momentum_iterations +=
            f.prescribed_.solve(f.layout_, gh, f.viscosity_, c, rhs, theta * dt / rho, t_new,
                                f.momentum_.cg_params(), rho_v, f.momentum_.cg_work(), f.u_[c]);
      } else if (box) {
        const double eta = f.viscosity_.implicit_eta();
        const double nu_dt = eta * dt / (rho * f.layout_.h_min() * f.layout_.h_min());
        f.report_.momentum_iterations += solve_immersed_momentum(
            f.momentum_, *box, f.layout_, gh, f.viscosity_, c, rhs, f.immersed_work_, theta * dt / rho, eta,
            t_new, nu_dt, f.params_.immersed_viscous_limit, f.u_[c]);
      } else if (f.momentum_.direct(c)) {
        f.momentum_.solve_direct(f.layout_, gh, f.viscosity_, c, rhs, theta * dt / rho,
                                 f.viscosity_.implicit_eta(), t_new, f.u_[c], f.params_.verify_direct_solves);
      } else {
        f.report_.momentum_iterations += f.momentum_.solve_iterative(f.layout_, gh, f.viscosity_, c, rhs,
                                                                     theta * dt / rho, t_new, f.u_[c]);
      }
      gh.predict_open_faces(c, f.u_[c], f.p_, dt / f.params_.density / f.layout_.h(c));
    }
    std::swap(f.expl_old_, f.expl_new_);
    f.dt_before_ = f.has_old_ ? f.dt_old_ : 0.0;
    f.dt_old_ = dt;
    f.has_old_ = true;
  }
};

}  // namespace proppant::cfd::detail
