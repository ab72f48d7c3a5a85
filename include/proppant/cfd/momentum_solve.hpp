#pragma once
/// \file
/// The Crank-Nicolson momentum solve of the flow engine: (I - beta D_c) x = rhs per velocity
/// component c, D_c = div(eta grad .), with the boundary values at t^{n+1}.
///
///   - Direct, by FFT (FftPoissonSolver::solve_shifted), when the viscosity is constant, there is
///     no mask and no open face is normal to the component: along its own axis the unknowns are
///     the interior faces between two prescribed faces (DST-I, RODFT00); across, cell-centred
///     with the mirror ghost (Dirichlet), zero gradient (Neumann) or periodic. The boundary data
///     are moved to the right-hand side first: b = rhs + beta D(boundary values only).
///   - Otherwise by conjugate gradients (core/solvers/conjugate_gradient.hpp) on the same
///     homogeneous operator, restricted to the fluid unknowns (identity on every other stored
///     entry: the MaskedOperator contract, with the masking fused into the ghost fill so that an
///     application costs one copy), Jacobi-preconditioned (the diagonal of the interior stencil:
///     it takes out the viscosity contrast of a power-law fluid). A solve that misses its
///     tolerance throws ConvergenceError.
/// The implicit operator D is the viscosity field's reference operator (viscosity_field.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/fft_poisson.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/solvers/conjugate_gradient.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// y = x - beta D_c x on the fluid unknowns of component c with homogeneous boundary data.
/// Vectors hold the unknowns only (the for_active order of `unknowns`); the scratch field must
/// be zero everywhere except on those unknowns and on the boundary faces and ghosts, which every
/// application rewrites.
template <class Viscosity>
struct HelmholtzOperator {
  const FaceLayout* layout;
  const GhostFiller* ghosts;
  const Viscosity* viscosity;
  const std::vector<Index>* unknowns;  ///< linear indices of the fluid unknowns of component c
  Field3<double>* scratch;             ///< a field-shaped work array
  int component;
  double beta;  ///< theta dt / rho [m^3 s / kg]
  double time;  ///< only passed to the ghost fill

  Index size() const { return static_cast<Index>(unknowns->size()); }
  void apply(const VecX& x, VecX& y) const {
    Field3<double>& s = *scratch;
    const std::vector<Index>& idx = *unknowns;
    const Index n = size();
    y.resize(n);
    for (Index k = 0; k < n; ++k) s[idx[static_cast<std::size_t>(k)]] = x[k];
    ghosts->velocity(component, s, time, true);
    for (Index k = 0; k < n; ++k) {
      const Index q = idx[static_cast<std::size_t>(k)];
      y[k] = s[q] - beta * viscosity->diffusion(*layout, component, s, q);
    }
  }
};

/// The per-component Crank-Nicolson solvers of one engine.
class MomentumSolver {
 public:
  MomentumSolver() = default;

  /// \param direct build the FFT solvers where the box faces allow them (the caller decides
  ///        whether the implicit viscosity is constant); a masked layout is solved by CG, and the
  ///        FFT solvers of the box then serve the immersed solid treatment
  ///        (immersed_momentum.hpp) and survive a mask change (relayout)
  MomentumSolver(const MacGrid& grid, const FaceLayout& L, bool direct, FftPlanning planning, CgParams cg)
      : cg_(cg) {
    if (direct)
      for (int c = 0; c < 3; ++c) make_helmholtz_solver(L, c, planning);
    for (int c = 0; c < 3; ++c)
      if (helmholtz_[c] && bc_work_.storage_size() == 0) bc_work_ = grid.make_field();
    cg_work_ = grid.make_field();
    relayout(L);
  }

  /// Follow a change of the solid mask (FaceLayout::set_mask): the CG unknowns are re-listed;
  /// FFT plans are kept.
  void relayout(const FaceLayout& L) {
    masked_ = L.masked();
    cg_work_.fill(0.0);
    for (int c = 0; c < 3; ++c) {
      unknowns_[c].clear();
      if (direct(c)) continue;
      L.for_active(c, [&](Index q) { unknowns_[c].push_back(q); });
    }
  }

  /// Whether component c is solved by FFT (an FFT solver exists and the layout is unmasked).
  bool direct(int c) const { return helmholtz_[c].has_value() && !masked_; }
  /// The FFT solver of the box for component c, or nullptr (outflow normal faces, variable
  /// implicit viscosity, direct solves switched off).
  FftPoissonSolver* box_solver(int c) { return helmholtz_[c] ? &*helmholtz_[c] : nullptr; }
  /// The CG unknowns of component c (linear face indices, for_active order) and the work field
  /// (zero except on those unknowns, boundary faces and ghosts: HelmholtzOperator's scratch).
  const std::vector<Index>& unknowns(int c) const { return unknowns_[c]; }
  Field3<double>& cg_work() { return cg_work_; }
  const CgParams& cg_params() const { return cg_; }

  /// Direct solve of (I - beta D_c) x = rhs for a constant viscosity eta; x gets the solution
  /// and its ghosts at time t. With verify, the residual of the solve is checked (ConvergenceError
  /// above 1e-10 relative: a wrong spectral axis or boundary fold would show there).
  template <class Viscosity>
  void solve_direct(const FaceLayout& L, const GhostFiller& ghosts, const Viscosity& visc, int c,
                    const Field3<double>& rhs, double beta, double eta, double t, Field3<double>& x,
                    bool verify = false) {
    // bc_work_ is zero on every position that is interior for some component: the fill below
    // writes only boundary faces and ghosts of c, and those of c's normal faces that are
    // interior positions of the other components are cleared again after the solve.
    Field3<double>& bc_only = bc_work_;
    ghosts.velocity(c, bc_only, t, false);
    auto& solver = *helmholtz_[c];
    double* buf = solver.data();
    const std::array<Index, 3>& m = solver.cells();
    const Index off = L.periodic(c) ? 0 : 1;
    std::array<Index, 3> lo{0, 0, 0};
    lo[c] = off;
    double bmax = 0.0;
    // Boundary data reach only the unknowns next to a non-periodic face.
    auto edge = [&](int a, Index idx) { return !L.periodic(a) && (idx == 0 || idx == m[a] - 1); };
    for (Index k = 0; k < m[2]; ++k)
      for (Index j = 0; j < m[1]; ++j) {
        const Index row = L.linear(lo[0], j + lo[1], k + lo[2]);
        const bool edge_row = edge(1, j) || edge(2, k);
        double* out = buf + m[0] * (j + m[1] * k);
        for (Index i = 0; i < m[0]; ++i) {
          out[i] = rhs[row + i];
          if (edge_row || edge(0, i)) out[i] += beta * visc.diffusion(L, c, bc_only, row + i);
          bmax = std::max(bmax, std::abs(out[i]));
        }
      }
    // A component at rest with no forcing (w of a 2D run) stays at rest: skip its transforms.
    if (bmax > 0.0) solver.solve_shifted(beta * eta);  // D = eta L for constant viscosity
    for (Index k = 0; k < m[2]; ++k)
      for (Index j = 0; j < m[1]; ++j) {
        const Index row = L.linear(lo[0], j + lo[1], k + lo[2]);
        const double* in = buf + m[0] * (j + m[1] * k);
        for (Index i = 0; i < m[0]; ++i) x[row + i] = in[i];
      }
    ghosts.velocity(c, x, t, false);
    if (verify) {
      double rmax = 0.0, scale = 0.0;
      L.for_active(c, [&](Index q) {
        rmax = std::max(rmax, std::abs(rhs[q] - (x[q] - beta * visc.diffusion(L, c, x, q))));
        scale = std::max(scale, std::abs(rhs[q]));
      });
      if (!(rmax <= 1e-10 * scale)) {
        std::ostringstream os;
        os << "IncompressibleFlow: the direct Crank-Nicolson solve of velocity component " << c
           << " at t = " << t << " s left a residual " << rmax << " (right-hand side " << scale << ")";
        throw ConvergenceError(os.str());
      }
    }
    ghosts.clear_normal_faces(c, bc_only);
  }

  /// Conjugate-gradient solve of (I - beta D_c) x = rhs; x holds the initial guess (u^n) and gets
  /// the solution with its ghosts at time t. Returns the iterations; throws ConvergenceError
  /// when the tolerance is not met.
  template <class Viscosity>
  int solve_iterative(const FaceLayout& L, const GhostFiller& ghosts, const Viscosity& visc, int c,
                      const Field3<double>& rhs, double beta, double t, Field3<double>& x) {
    const std::vector<Index>& idx = unknowns_[c];
    const Index n = static_cast<Index>(idx.size());
    // Boundary data to the right-hand side: b = rhs + beta D(boundary values only).
    Field3<double>& work = cg_work_;
    work.fill(0.0);
    ghosts.velocity(c, work, t, false);
    // A moving solid's faces carry its velocity (held in x): boundary data too.
    if (L.masked())
      L.for_faces(c, true, [&](Index, Index, Index, Index q) {
        if (L.solid_face(c, q)) work[q] = x[q];
      });
    b_.resize(n);
    x_.resize(n);
    diag_.resize(n);
    for (Index k = 0; k < n; ++k) {
      const Index q = idx[static_cast<std::size_t>(k)];
      b_[k] = rhs[q] + beta * visc.diffusion(L, c, work, q);
      x_[k] = x[q];
      diag_[k] = 1.0 - beta * visc.diffusion_diagonal(L, c, q);
    }
    work.fill(0.0);  // from here the operator's scratch
    const JacobiPreconditioner jacobi(diag_);
    const HelmholtzOperator<Viscosity> op{&L, &ghosts, &visc, &idx, &work, c, beta, t};
    const CgResult res = conjugate_gradient(op, b_, x_, cg_, jacobi);
    if (!res.converged) {
      std::ostringstream who;
      who << "IncompressibleFlow: Crank-Nicolson solve of velocity component " << c << " at t = " << t
          << " s";
      require_converged(who.str(), res, cg_);
    }
    for (Index k = 0; k < n; ++k) x[idx[static_cast<std::size_t>(k)]] = x_[k];
    ghosts.velocity(c, x, t, false);
    return res.iterations;
  }

 private:
  // The direct solver of (I - beta D_c) for component c, when the normal axis has prescribed
  // values on both ends (or is periodic).
  void make_helmholtz_solver(const FaceLayout& L, int c, FftPlanning planning) {
    if (auto sp = box_helmholtz_axes(L, c)) helmholtz_[c].emplace(std::move(*sp), planning);
  }

 public:
  /// The spectral axes of the box FFT solver of (I - beta eta L) for component c (unmasked box),
  /// or nothing where an open face is normal to c or the normal axis has fewer than 2 cells.
  static std::optional<std::array<SpectralAxis, 3>> box_helmholtz_axes(const FaceLayout& L, int c) {
    std::array<SpectralAxis, 3> sp;
    for (int a = 0; a < 3; ++a) {
      const double h = L.h(a);
      if (L.periodic(a)) {
        sp[a] = SpectralAxis::cell_centred(L.n(a), h, PoissonAxis::periodic);
        continue;
      }
      if (a == c) {
        // Outflow normal faces: CG handles them (a VelocityOutlet's normal face is prescribed).
        if (L.open(a, 0) || L.open(a, 1) || L.n(a) < 2) return std::nullopt;
        sp[a] = SpectralAxis::vertex_dirichlet(L.n(a), h);
      } else {
        // Tangential: prescribed value (mirror ghost) = Dirichlet; zero gradient (open faces,
        // VelocityOutlet) = Neumann.
        const bool open_lo = L.zero_gradient_tangential(a, 0);
        const bool open_hi = L.zero_gradient_tangential(a, 1);
        const PoissonAxis kind =
            open_lo ? (open_hi ? PoissonAxis::neumann_neumann : PoissonAxis::neumann_dirichlet)
                    : (open_hi ? PoissonAxis::dirichlet_neumann : PoissonAxis::dirichlet_dirichlet);
        sp[a] = SpectralAxis::cell_centred(L.n(a), h, kind);
      }
    }
    return sp;
  }

 private:
  CgParams cg_;
  std::array<std::optional<FftPoissonSolver>, 3> helmholtz_;
  std::array<std::vector<Index>, 3> unknowns_;  // CG components only: the fluid unknowns
  bool masked_ = false;
  Field3<double> bc_work_;  // direct solves: boundary values only
  Field3<double> cg_work_;  // iterative solves: boundary values, then the operator's scratch
  VecX b_, x_, diag_;
};

}  // namespace proppant::cfd
