#pragma once
/// \file
/// A velocity prescribed on a set of faces and imposed INSIDE the Crank-Nicolson momentum solve
/// (IncompressibleFlow::set_prescribed_velocity): the engine hook of a fictitious-domain
/// coupling with sub-cell solid fractions (coupling/fictitious_domain.hpp).
///
/// Face q of component c carries a weight f in (0, 1] (the solid fraction of its control
/// volume) and a velocity u_p (the rigid-body velocity there). On those faces the predictor
/// solves, instead of (I - beta D) u = rhs,
///     (1 - f) [(I - beta D) u - rhs] = f (u_p - u)  <=>  (I - beta D + kappa) u = rhs + kappa u_p,
/// kappa = f / (1 - f): an implicit Brinkman penalisation whose solution blends the fluid
/// equation and the rigid-body value with the weights (1 - f, f). f = 1 fixes u = u_p (the face
/// leaves the unknowns and enters as boundary data). The system stays symmetric positive
/// definite and is solved by conjugate gradients over the fluid unknowns, Jacobi-preconditioned
/// (the diagonal carries the penalty exactly, so the conditioning does not grow with kappa).
/// Because the imposition is part of the implicit viscous solve, the step's diffusion sees the
/// body; the steady state has u = f u_p + (1 - f) u_fluid on every covered face exactly (the
/// projection's correction vanishes with the pressure increment), with no leak of order
/// sqrt(nu dt) as when u* is blended after the solve.
///
/// Exchanged momentum: after the solve, r = (I - beta D) u - rhs on a prescribed face is the
/// velocity change the imposition gave the fluid in this step (= kappa (u_p - u); the reaction of
/// the constraint for f = 1); rho V r is the impulse [kg m/s]. Several entries on one face (two
/// bodies sharing a control volume) are merged: f = min(1, sum f_e), u_p = sum f_e u_e / sum f_e,
/// and the impulse is shared in proportion to f_e. Entries on faces that are not fluid unknowns
/// (box walls, the engine's own solid mask) are ignored and get a zero impulse.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/cfd/detail/prescribed_preconditioner.hpp"
#include "proppant/cfd/detail/prescribed_rows.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/momentum_solve.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/solvers/conjugate_gradient.hpp"
#include "proppant/core/solvers/linear_operator.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// How an entry's weight w enters its face's row (kappa = w / (1 - w) in both):
///   - blend (the default): penalty kappa diag(I - dt/rho D), the blend u = (1 - w) u_row + w u_p
///     described above (w the covered fraction);
///   - stencil: penalty kappa (a - 1) / 3, a - 1 = -beta diag(D) = beta mu sum_b 2 / h_b^2, i.e.
///     the row gets kappa (2 mu / h^2) (dt / 2 rho) (u - u_p) on a cubic grid: in a steady state
///     the face holds kappa mu / h^2 (u - u_p) = div tau - grad p + ..., a viscous penalty with no
///     1/dt part, so the steady solution does not depend on dt at all. The fictitious domain uses
///     it with kappa from the face's signed distance to the surface (coupling/detail/fd_stencil.hpp).
enum class PrescribedWeighting { blend, stencil };

/// Faces with a prescribed velocity, per velocity component.
struct PrescribedVelocity {
  PrescribedWeighting weighting = PrescribedWeighting::blend;  ///< how weights enter the rows
  /// The solve's preconditioner: Jacobi, or the box FFT solve (detail/prescribed_preconditioner.hpp)
  /// where beta eta / h_min^2 (half the viscous number nu dt / h_min^2 of Crank-Nicolson) exceeds
  /// this, for a constant viscosity on an unmasked box whose FFT solver exists. Measured on one
  /// sphere at 16 cells/D (docs/performance.md): 1.8-5.9x fewer iterations over viscous numbers
  /// 4e-4 - 40, but 1.2-3.4x the CPU time (an FFT solve costs about eight operator applications),
  /// hence never by default (infinity). >= 0.
  double fft_preconditioner_above = std::numeric_limits<double>::infinity();
  struct Entry {
    Index face;       ///< linear face index (Field3 storage index of component c)
    double weight;    ///< f in (0, 1]: the covered fraction of the face's control volume
    double velocity;  ///< u_p [m/s]
  };
  std::array<std::vector<Entry>, 3> entries;

  /// Add one entry; weight in (0, 1] and a finite velocity, else InvalidParameter.
  void add(int c, Index face, double weight, double velocity) {
    if (c < 0 || c > 2)
      throw InvalidParameter("PrescribedVelocity: component = " + std::to_string(c) + " is outside [0, 2]");
    if (!(weight > 0.0 && weight <= 1.0)) throw_invalid("PrescribedVelocity", "weight", weight, "(0, 1]");
    require_finite("PrescribedVelocity", "velocity", velocity);
    entries[static_cast<std::size_t>(c)].push_back({face, weight, velocity});
  }
  void clear() {
    for (auto& e : entries) e.clear();
  }
  bool empty() const { return entries[0].empty() && entries[1].empty() && entries[2].empty(); }
};

namespace detail {

// (I - beta D + diag(kappa)) on the packed unknowns.
template <class Viscosity>
struct PenalisedHelmholtz {
  HelmholtzOperator<Viscosity> base;
  const VecX* kappa;
  Index size() const { return base.size(); }
  void apply(const VecX& x, VecX& y) const {
    base.apply(x, y);
    y += kappa->cwiseProduct(x);
  }
};

}  // namespace detail

/// The engine's copy of a PrescribedVelocity, merged per face, with the solve and the impulses.
class PrescribedSolve {
 public:
  /// Install `pv` for layout L (validates the face indices). Clears the impulses.
  void set(const FaceLayout& L, const PrescribedVelocity& pv) {
    const auto n = static_cast<std::size_t>(L.storage_size());
    weighting_ = pv.weighting;
    if (!(pv.fft_preconditioner_above >= 0.0))
      throw_invalid("IncompressibleFlow::set_prescribed_velocity", "fft_preconditioner_above",
                    pv.fft_preconditioner_above, "[0, inf]");
    fft_above_ = pv.fft_preconditioner_above;
    for (int c = 0; c < 3; ++c) {
      auto& m = merged_[c];
      m.face.clear();
      m.weight.clear();
      m.velocity.clear();
      const auto& in = pv.entries[static_cast<std::size_t>(c)];
      entry_slot_[c].assign(in.size(), -1);
      impulse_[c].assign(in.size(), 0.0);
      if (in.empty()) continue;
      slot_of_.assign(n, -1);
      for (std::size_t e = 0; e < in.size(); ++e) {
        const Index q = in[e].face;
        if (q < 0 || static_cast<std::size_t>(q) >= n)
          throw_invalid("IncompressibleFlow::set_prescribed_velocity", "face index", static_cast<double>(q),
                        "[0, storage size)");
        if (L.flag(c, q) != FaceFlag::active) continue;  // a wall or solid face keeps its value
        int& s = slot_of_[static_cast<std::size_t>(q)];
        if (s < 0) {
          s = static_cast<int>(m.face.size());
          m.face.push_back(q);
          m.weight.push_back(0.0);
          m.velocity.push_back(0.0);
        }
        m.weight[static_cast<std::size_t>(s)] += in[e].weight;
        m.velocity[static_cast<std::size_t>(s)] += in[e].weight * in[e].velocity;
        entry_slot_[c][e] = s;
      }
      entry_weight_[c].resize(in.size());
      for (std::size_t e = 0; e < in.size(); ++e) entry_weight_[c][e] = in[e].weight;
      sum_weight_[c] = m.weight;
      for (std::size_t s = 0; s < m.face.size(); ++s) {
        m.velocity[s] /= m.weight[s];
        m.weight[s] = std::min(1.0, m.weight[s]);
      }
    }
  }
  void clear() {
    for (int c = 0; c < 3; ++c) {
      merged_[c] = {};
      entry_slot_[c].clear();
      impulse_[c].clear();
    }
  }
  /// Whether component c has prescribed faces.
  bool any(int c) const { return !merged_[c].face.empty(); }
  bool any() const { return any(0) || any(1) || any(2); }

  /// The impulse rho V r given to the fluid by each entry of component c in the last solve [kg m/s].
  const std::vector<double>& impulse(int c) const { return impulse_[c]; }

  /// Solve (I - beta D_c + kappa) x = rhs + kappa u_p over the fluid unknowns of component c (the
  /// fixed faces f = 1 as boundary data; solid-mask faces hold their velocity in x), boundary
  /// values at time t; x gets the solution with its ghosts. Records the impulses (rho V per face:
  /// density and control volume). Returns the CG iterations; ConvergenceError if it fails.
  template <class Viscosity>
  int solve(const FaceLayout& L, const GhostFiller& ghosts, const Viscosity& visc, int c,
            const Field3<double>& rhs, double beta, double t, const CgParams& cg, double rho_volume,
            Field3<double>& work, Field3<double>& x) {
    const Merged& m = merged_[c];
    const auto n_store = static_cast<std::size_t>(L.storage_size());
    kappa_full_.assign(n_store, 0.0);  // -1: fixed face
    for (std::size_t s = 0; s < m.face.size(); ++s) {
      const auto q = static_cast<std::size_t>(m.face[s]);
      const double f = m.weight[s];
      kappa_full_[q] = f >= 1.0 ? -1.0 : f / (1.0 - f);
      if (f >= 1.0) x[m.face[s]] = m.velocity[s];
    }
    idx_.clear();
    L.for_active(c, [&](Index q) {
      if (kappa_full_[static_cast<std::size_t>(q)] >= 0.0) idx_.push_back(q);
    });
    // Boundary data: box faces at t, solid-mask faces and fixed prescribed faces from x.
    work.fill(0.0);
    if (L.masked())
      L.for_faces(c, true, [&](Index, Index, Index, Index q) {
        if (L.solid_face(c, q)) work[q] = x[q];
      });
    for (std::size_t s = 0; s < m.face.size(); ++s)
      if (m.weight[s] >= 1.0) work[m.face[s]] = m.velocity[s];
    ghosts.velocity(c, work, t, false);
    up_.resize(n_store);
    for (std::size_t s = 0; s < m.face.size(); ++s) up_[static_cast<std::size_t>(m.face[s])] = m.velocity[s];
    const auto n = static_cast<Index>(idx_.size());
    b_.resize(n);
    x_.resize(n);
    diag_.resize(n);
    kappa_.resize(n);
    // A constant implicit viscosity on an unmasked layout is evaluated by runs of contiguous
    // unknowns, bitwise the same (detail/prescribed_rows.hpp); its diagonal is one number.
    const bool rows = by_rows(L, visc);
    const double eta = rows ? visc.implicit_eta() : 0.0;
    const double diag_rows = rows && n > 0 ? visc.diffusion_diagonal(L, c, idx_[0]) : 0.0;
    auto set_row = [&](Index k, Index q, double diffusion_of_work, double diagonal) {
      const double a = 1.0 - beta * diagonal;  // diagonal of I - beta D
      const double kap = kappa_full_[static_cast<std::size_t>(q)] *
                         (weighting_ == PrescribedWeighting::blend ? 2.0 * a - 1.0 : (a - 1.0) / 3.0);
      b_[k] = rhs[q] + beta * diffusion_of_work + kap * up_[static_cast<std::size_t>(q)];
      x_[k] = x[q];
      kappa_[k] = kap;
      diag_[k] = a + kap;
    };
    if (rows) {
      detail::unknown_runs(idx_, runs_);
      lap_.resize(static_cast<std::size_t>(L.n(0)) + 1);
      for (const detail::UnknownRun& r : runs_) {
        stencil::laplacian_row(L, work, r.q0, r.len, lap_.data());
        for (Index i = 0; i < r.len; ++i)
          set_row(r.k0 + i, r.q0 + i, eta * lap_[static_cast<std::size_t>(i)], diag_rows);
      }
    } else {
      for (Index k = 0; k < n; ++k) {
        const Index q = idx_[static_cast<std::size_t>(k)];
        set_row(k, q, visc.diffusion(L, c, work, q), visc.diffusion_diagonal(L, c, q));
      }
    }
    work.fill(0.0);                                   // the operator's scratch
    jacobi_.inverse_diagonal = diag_.cwiseInverse();  // kept: no fresh pages per solve
    const JacobiPreconditioner& jacobi = jacobi_;
    CgResult res;
    if (rows) {
      const detail::RowPenalisedHelmholtz op{&L, &ghosts, &runs_, n, &work, &kappa_, c, beta, eta, t};
      FftPoissonSolver* box = fft_preconditioned(L, beta * eta) ? box_solver(L, c) : nullptr;
      if (box) {
        fixed_.clear();
        for (std::size_t s = 0; s < m.face.size(); ++s)
          if (m.weight[s] >= 1.0) fixed_.push_back(m.face[s]);
        const detail::ScaledBoxPreconditioner pre{
            {{&L, box, c}, &idx_, &work, beta * eta}, &kappa_, &diag_, &fixed_, &masked_r_};
        res = conjugate_gradient(op, b_, x_, cg, pre, cg_work_);
      } else {
        res = conjugate_gradient(op, b_, x_, cg, jacobi, cg_work_);
      }
      last_preconditioner_[c] = box ? 1 : 0;
    } else {
      const detail::PenalisedHelmholtz<Viscosity> op{{&L, &ghosts, &visc, &idx_, &work, c, beta, t}, &kappa_};
      res = conjugate_gradient(op, b_, x_, cg, jacobi, cg_work_);
    }
    if (!res.converged) {
      std::ostringstream who;
      who << "IncompressibleFlow: Crank-Nicolson solve with prescribed velocity, component " << c
          << " at t = " << t << " s";
      require_converged(who.str(), res, cg);
    }
    for (Index k = 0; k < n; ++k) x[idx_[static_cast<std::size_t>(k)]] = x_[k];
    ghosts.velocity(c, x, t, false);
    // Impulses: r = (I - beta D) x - rhs on each merged face, shared among its entries. The
    // residual the solve leaves on the free rows (solver tolerance) is momentum the fluid got too:
    // it is shared in proportion to the weights, so that the fluid's momentum change equals the
    // impulses exactly (the momentum balance of a coupling).
    std::vector<double> r(m.face.size());
    double r_free = 0.0, w_all = 0.0;
    for (std::size_t s = 0; s < m.face.size(); ++s) {
      const Index q = m.face[s];
      r[s] = x[q] - beta * visc.diffusion(L, c, x, q) - rhs[q];
      kappa_full_[static_cast<std::size_t>(q)] = -2.0;  // marks a prescribed face
      w_all += m.weight[s];
    }
    if (rows) {
      detail::for_laplacian_rows(L, c, x, lap_, [&](Index q0, Index len, const double* lap) {
        for (Index i = 0; i < len; ++i) {
          const Index q = q0 + i;
          if (kappa_full_[static_cast<std::size_t>(q)] > -2.0)
            r_free += x[q] - beta * (eta * lap[i]) - rhs[q];
        }
      });
    } else {
      L.for_active(c, [&](Index q) {
        if (kappa_full_[static_cast<std::size_t>(q)] > -2.0)
          r_free += x[q] - beta * visc.diffusion(L, c, x, q) - rhs[q];
      });
    }
    const auto& slot = entry_slot_[c];
    for (std::size_t e = 0; e < slot.size(); ++e) {
      if (slot[e] < 0) continue;
      const auto s = static_cast<std::size_t>(slot[e]);
      impulse_[c][e] = rho_volume * (r[s] / sum_weight_[c][s] + r_free / w_all) * entry_weight_[c][e];
    }
    return res.iterations;
  }

  /// Whether the last solve of component c used the box-FFT preconditioner
  /// (detail/prescribed_preconditioner.hpp) instead of Jacobi.
  bool fft_preconditioned_last(int c) const { return last_preconditioner_[c] != 0; }

 private:
  bool fft_preconditioned(const FaceLayout& L, double shift) const {
    return shift / (L.h_min() * L.h_min()) > fft_above_;
  }
  // The box FFT solver of component c, made on first use (nullptr where the box has none).
  FftPoissonSolver* box_solver(const FaceLayout& L, int c) {
    auto& b = box_[c];
    if (!b.tried) {
      b.tried = true;
      if (auto sp = MomentumSolver::box_helmholtz_axes(L, c))
        b.solver = std::make_unique<FftPoissonSolver>(std::move(*sp));
    }
    return b.solver.get();
  }
  // A lazily made solver that a copy of the engine makes again (FFTW plans are not copied).
  struct LazyBox {
    bool tried = false;
    std::unique_ptr<FftPoissonSolver> solver;
    LazyBox() = default;
    LazyBox(const LazyBox&) {}
    LazyBox& operator=(const LazyBox&) {
      tried = false;
      solver.reset();
      return *this;
    }
    LazyBox(LazyBox&&) noexcept = default;
    LazyBox& operator=(LazyBox&&) noexcept = default;
  };

  // Whether the solve runs by rows: a constant implicit viscosity (stencil::diffusion with one
  // eta) on an unmasked layout.
  template <class Viscosity>
  static bool by_rows(const FaceLayout& L, const Viscosity& visc) {
    if constexpr (requires { visc.implicit_is_constant() && visc.implicit_eta() > 0.0; })
      return !L.masked() && visc.implicit_is_constant();
    else
      return false;
  }

  struct Merged {
    std::vector<Index> face;
    std::vector<double> weight, velocity;
  };

  PrescribedWeighting weighting_ = PrescribedWeighting::blend;
  std::array<Merged, 3> merged_;
  std::array<std::vector<int>, 3> entry_slot_;
  std::array<std::vector<double>, 3> entry_weight_, sum_weight_, impulse_;
  std::vector<int> slot_of_;
  std::vector<double> kappa_full_, up_, lap_;
  std::vector<Index> idx_;
  std::vector<detail::UnknownRun> runs_;
  std::vector<Index> fixed_;
  std::array<LazyBox, 3> box_;
  std::array<int, 3> last_preconditioner_{0, 0, 0};
  double fft_above_ = std::numeric_limits<double>::infinity();
  VecX masked_r_;
  JacobiPreconditioner jacobi_{VecX()};
  CgWorkspace cg_work_;
  VecX b_, x_, diag_, kappa_;
};

}  // namespace proppant::cfd
