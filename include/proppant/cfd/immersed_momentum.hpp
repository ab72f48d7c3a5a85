#pragma once
/// \file
/// The immersed treatment of a solid mask in the Crank-Nicolson momentum solve: the masked
/// system (I - beta D_m) u* = rhs (the solid faces hold the solid's velocity, tangential fluxes
/// mirrored about the wall half-way, exactly the discretisation of the exact treatment) solved
/// with the FFT solver of the unmasked box, in increment form:
///
///     R = rhs - (I - beta D_m) u^n           (the masked residual of u^n, one stencil pass)
///     delta = M^{-1} R,  M = I - beta eta L_box,   u* = u^n + delta   on the fluid faces
///
/// Where the step's viscous number nu dt / h_min^2 is at most FlowParams::immersed_viscous_limit,
/// one FFT solve (the cost of the unmasked step). Because the increment form only changes how
/// the residual is reduced, a steady state is exactly that of the masked discretisation (R = 0);
/// away from walls M is the masked operator, so the scheme is Crank-Nicolson there; next to a
/// wall the box solve lets the increment spread into the solid (M^{-1} restricted to the fluid
/// is softer than the masked inverse, a Schur complement), which is stable only while
/// nu dt / h^2 stays small: measured stable at 0.81 and unstable at 1.15 on the Zick & Homsy
/// sphere array, stable at 1.0 for one-cell plates and columns (tests/cfd/solid.test.cpp), so
/// the default limit is 0.5. Above it the same increment is found by conjugate gradients on the
/// masked operator preconditioned by that FFT solve, to the momentum tolerance of the whole
/// system (||r|| <= momentum_tolerance ||rhs||).

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/fft_poisson.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/momentum_solve.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/solvers/conjugate_gradient.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

namespace detail {

/// Copies between a whole field (fluid faces of component c) and the packed unknowns of the box
/// FFT solver of that component (every face between two prescribed box faces).
struct BoxPacking {
  const FaceLayout* layout;
  FftPoissonSolver* solver;
  int component;

  /// f(packed index, linear face index) over the solver's unknowns.
  template <class F>
  void each(F&& f) const {
    const std::array<Index, 3>& m = solver->cells();
    std::array<Index, 3> lo{0, 0, 0};
    lo[component] = layout->periodic(component) ? 0 : 1;
    for (Index k = 0; k < m[2]; ++k)
      for (Index j = 0; j < m[1]; ++j) {
        const Index row = layout->linear(lo[0], j + lo[1], k + lo[2]);
        const Index prow = m[0] * (j + m[1] * k);
        for (Index i = 0; i < m[0]; ++i) f(prow + i, row + i);
      }
  }
};

/// z = M^{-1} r for vectors packed over the CG unknowns of component c (`unknowns`, linear
/// face indices): one box FFT solve, the unknowns scattered into the solver's layout (zero on
/// every other face) through a field-shaped scratch.
struct BoxHelmholtzPreconditioner {
  BoxPacking pack;
  const std::vector<Index>* unknowns;
  Field3<double>* scratch;
  double shift;  ///< beta eta [m^2]

  void apply_inverse(const VecX& r, VecX& z) const {
    const FaceLayout& L = *pack.layout;
    const int c = pack.component;
    const std::vector<Index>& idx = *unknowns;
    Field3<double>& s = *scratch;
    const Index n = static_cast<Index>(idx.size());
    for (Index k = 0; k < n; ++k) s[idx[static_cast<std::size_t>(k)]] = r[k];
    double* buf = pack.solver->data();
    pack.each([&](Index pk, Index q) { buf[pk] = L.flag(c, q) == FaceFlag::active ? s[q] : 0.0; });
    pack.solver->solve_shifted(shift);
    pack.each([&](Index pk, Index q) {
      if (L.flag(c, q) == FaceFlag::active) s[q] = buf[pk];
    });
    z.resize(n);
    for (Index k = 0; k < n; ++k) z[k] = s[idx[static_cast<std::size_t>(k)]];
  }
};

}  // namespace detail

/// Increment-form Crank-Nicolson solve of component c with the box FFT solver `box` (see the
/// file comment). x holds u^n (solid faces at the solid velocity) on entry and u* with its
/// ghosts at time t on exit. dn holds D(u^n) on the fluid faces (evaluated with the boundary
/// values of t^n by the predictor, which equal those of t^{n+1} unless an Inflow face varies in
/// time: then the residual is re-evaluated with the ghosts of t^{n+1}); it is overwritten.
/// viscous_number = eta dt / (rho h_min^2); limit: the one-solve bound. Returns the CG
/// iterations (0 for the one-solve path).
template <class Viscosity>
int solve_immersed_momentum(MomentumSolver& momentum, FftPoissonSolver& box, const FaceLayout& L,
                            const GhostFiller& ghosts, const Viscosity& visc, int c,
                            const Field3<double>& rhs, Field3<double>& dn, double beta, double eta, double t,
                            double viscous_number, double limit, Field3<double>& x) {
  // R = rhs - (x - beta D x), kept in dn (on the one-solve path straight into the FFT buffer).
  const bool fresh_ghosts = ghosts.has_inflow();
  if (fresh_ghosts) {
    ghosts.velocity(c, x, t, false);
    L.for_active(c, [&](Index q) { dn[q] = rhs[q] - (x[q] - beta * visc.diffusion(L, c, x, q)); });
  }
  const detail::BoxPacking pack{&L, &box, c};
  int iterations = 0;
  if (viscous_number <= limit) {
    double* buf = box.data();
    bool any = false;
    pack.each([&](Index pk, Index q) {
      double r = 0.0;
      if (L.flag(c, q) == FaceFlag::active) r = fresh_ghosts ? dn[q] : rhs[q] - x[q] + beta * dn[q];
      buf[pk] = r;
      any = any || r != 0.0;
    });
    if (any) {
      box.solve_shifted(beta * eta);
      pack.each([&](Index pk, Index q) {
        if (L.flag(c, q) == FaceFlag::active) x[q] += buf[pk];
      });
    }
  } else {
    if (!fresh_ghosts) L.for_active(c, [&](Index q) { dn[q] = rhs[q] - x[q] + beta * dn[q]; });
    const Field3<double>& residual = dn;
    double rr = 0.0, bb = 0.0;
    L.for_active(c, [&](Index q) {
      rr += residual[q] * residual[q];
      bb += rhs[q] * rhs[q];
    });
    const CgParams& whole = momentum.cg_params();
    const double target = whole.relative_tolerance * std::sqrt(bb);
    if (std::sqrt(rr) > target) {
      const std::vector<Index>& idx = momentum.unknowns(c);
      const Index n = static_cast<Index>(idx.size());
      VecX b(n), d = VecX::Zero(n);
      for (Index k = 0; k < n; ++k) b[k] = residual[idx[static_cast<std::size_t>(k)]];
      Field3<double>& work = momentum.cg_work();
      work.fill(0.0);  // the operator's scratch: zero off the unknowns
      const HelmholtzOperator<Viscosity> op{&L, &ghosts, &visc, &idx, &work, c, beta, t};
      const detail::BoxHelmholtzPreconditioner pre{pack, &idx, &dn, beta * eta};  // dn is free now
      const CgParams cg{std::min(0.5, target / std::sqrt(rr)), whole.max_iterations};
      const CgResult res = conjugate_gradient(op, b, d, cg, pre);
      if (!res.converged) {
        std::ostringstream who;
        who << "IncompressibleFlow: immersed Crank-Nicolson solve of velocity component " << c
            << " at t = " << t << " s";
        require_converged(who.str(), res, cg);
      }
      for (Index k = 0; k < n; ++k) x[idx[static_cast<std::size_t>(k)]] += d[k];
      iterations = res.iterations;
    }
  }
  ghosts.velocity(c, x, t, false);
  return iterations;
}

}  // namespace proppant::cfd
