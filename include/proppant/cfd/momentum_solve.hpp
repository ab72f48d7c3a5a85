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
///     application costs one copy). A solve that misses its tolerance throws ConvergenceError.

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

/// y = x - beta D_c x on the fluid unknowns of component c (homogeneous boundary data), y = x on
/// every other stored entry. Vectors are whole fields in the shared storage layout.
template <class Viscosity>
struct HelmholtzOperator {
  const FaceLayout* layout;
  const GhostFiller* ghosts;
  const Viscosity* viscosity;
  const std::vector<char>* free;  ///< 1 on the unknowns of component c
  Field3<double>* scratch;        ///< a field-shaped work array
  int component;
  double beta;  ///< theta dt / rho [m^3 s / kg]
  double time;  ///< only passed to the ghost fill

  Index size() const { return layout->storage_size(); }
  void apply(const VecX& x, VecX& y) const {
    Field3<double>& s = *scratch;
    const Index n = size();
    y.resize(n);
    for (Index q = 0; q < n; ++q) {
      const bool f = (*free)[static_cast<std::size_t>(q)] != 0;
      s[q] = f ? x[q] : 0.0;
      y[q] = x[q];
    }
    ghosts->velocity(component, s, time, true);
    const int c = component;
    layout->for_active(c, [&](Index q) { y[q] = s[q] - beta * viscosity->diffusion(*layout, c, s, q); });
  }
};

/// The per-component Crank-Nicolson solvers of one engine.
class MomentumSolver {
 public:
  MomentumSolver() = default;

  /// \param direct build the FFT solvers where the box faces allow them
  ///        (the caller decides whether the viscosity is constant); a masked layout is solved by
  ///        CG, and the FFT solvers of the box then serve the immersed solid treatment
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
    for (int c = 0; c < 3; ++c) {
      free_[c].clear();
      if (direct(c)) continue;
      free_[c].assign(static_cast<std::size_t>(L.storage_size()), 0);
      L.for_active(c, [&](Index q) { free_[c][static_cast<std::size_t>(q)] = 1; });
    }
  }

  /// Whether component c is solved by FFT (an FFT solver exists and the layout is unmasked).
  bool direct(int c) const { return helmholtz_[c].has_value() && !masked_; }
  /// The FFT solver of the box for component c, or nullptr (outflow normal faces, variable
  /// viscosity, direct solves switched off).
  FftPoissonSolver* box_solver(int c) { return helmholtz_[c] ? &*helmholtz_[c] : nullptr; }
  /// The CG unknowns of component c (1 = free), the work field and the CG controls.
  const std::vector<char>& free(int c) const { return free_[c]; }
  Field3<double>& cg_work() { return cg_work_; }
  const CgParams& cg_params() const { return cg_; }

  /// Direct solve of (I - beta D_c) x = rhs for a constant viscosity eta; x gets the solution
  /// and its ghosts at time t.
  template <class Viscosity>
  void solve_direct(const FaceLayout& L, const GhostFiller& ghosts, const Viscosity& visc, int c,
                    const Field3<double>& rhs, double beta, double eta, double t, Field3<double>& x) {
    // bc_work_ is zero everywhere except on boundary faces and ghosts, which the fill rewrites.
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
  }

  /// Conjugate-gradient solve of (I - beta D_c) x = rhs; x holds the initial guess (u^n) and gets
  /// the solution with its ghosts at time t. Returns the iterations; throws ConvergenceError
  /// when the tolerance is not met.
  template <class Viscosity>
  int solve_iterative(const FaceLayout& L, const GhostFiller& ghosts, const Viscosity& visc, int c,
                      const Field3<double>& rhs, double beta, double t, Field3<double>& x) {
    const std::vector<char>& free = free_[c];
    const Index n = L.storage_size();
    // Boundary data to the right-hand side: b = rhs + beta D(boundary values only).
    Field3<double>& bc_only = cg_work_;
    bc_only.fill(0.0);
    ghosts.velocity(c, bc_only, t, false);
    // A moving solid's faces carry its velocity (held in x): boundary data too.
    if (L.masked())
      L.for_faces(c, true, [&](Index, Index, Index, Index q) {
        if (L.solid_face(c, q)) bc_only[q] = x[q];
      });
    b_.setZero(n);
    x_.setZero(n);
    L.for_active(c, [&](Index q) {
      b_[q] = rhs[q] + beta * visc.diffusion(L, c, bc_only, q);
      x_[q] = x[q];
    });
    const HelmholtzOperator<Viscosity> op{&L, &ghosts, &visc, &free, &bc_only, c, beta, t};
    const CgResult res = conjugate_gradient(op, b_, x_, cg_);
    if (!res.converged) {
      std::ostringstream who;
      who << "IncompressibleFlow: Crank-Nicolson solve of velocity component " << c << " at t = " << t
          << " s";
      require_converged(who.str(), res, cg_);
    }
    L.for_active(c, [&](Index q) { x[q] = x_[q]; });
    ghosts.velocity(c, x, t, false);
    return res.iterations;
  }

 private:
  // The direct solver of (I - beta D_c) for component c, when the normal axis has prescribed
  // values on both ends (or is periodic).
  void make_helmholtz_solver(const FaceLayout& L, int c, FftPlanning planning) {
    std::array<SpectralAxis, 3> sp;
    for (int a = 0; a < 3; ++a) {
      const double h = L.h(a);
      if (L.periodic(a)) {
        sp[a] = SpectralAxis::cell_centred(L.n(a), h, PoissonAxis::periodic);
        continue;
      }
      const bool open_lo = L.open(a, 0);
      const bool open_hi = L.open(a, 1);
      if (a == c) {
        if (open_lo || open_hi || L.n(a) < 2) return;  // outflow normal faces: CG handles them
        sp[a] = SpectralAxis::vertex_dirichlet(L.n(a), h);
      } else {
        // Tangential: prescribed value (mirror ghost) = Dirichlet; zero gradient = Neumann.
        const PoissonAxis kind =
            open_lo ? (open_hi ? PoissonAxis::neumann_neumann : PoissonAxis::neumann_dirichlet)
                    : (open_hi ? PoissonAxis::dirichlet_neumann : PoissonAxis::dirichlet_dirichlet);
        sp[a] = SpectralAxis::cell_centred(L.n(a), h, kind);
      }
    }
    helmholtz_[c].emplace(std::move(sp), planning);
  }

  CgParams cg_;
  std::array<std::optional<FftPoissonSolver>, 3> helmholtz_;
  std::array<std::vector<char>, 3> free_;  // CG components only
  bool masked_ = false;
  Field3<double> bc_work_;  // direct solves: boundary values only
  Field3<double> cg_work_;  // iterative solves: boundary values, then the operator's scratch
  VecX b_, x_;
};

}  // namespace proppant::cfd
