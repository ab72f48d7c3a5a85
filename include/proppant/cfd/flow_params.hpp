#pragma once
/// \file
/// The flow engine's runtime parameters (FlowParams) and their validation, the per-step
/// diagnostics (StepReport) and the empty forcing hook (NoForcing): what a caller of
/// IncompressibleFlow (incompressible_flow.hpp) sets and reads, apart from the engine itself.

#include <limits>

#include "proppant/cfd/fft_poisson.hpp"
#include "proppant/cfd/parallel_loops.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/cfd/viscosity_field.hpp"
#include "proppant/core/error.hpp"

namespace proppant::cfd {

/// Runtime parameters of the flow engine.
struct FlowParams {
  double density = 1000.0;  ///< rho [kg/m^3], > 0 (water)
  double cfl = 0.5;         ///< target Courant number of the adaptive step, (0, cfl_limit]
  double cfl_limit = 1.0;   ///< monitor: a step above this Courant number is unstable
  double max_time_step = std::numeric_limits<double>::infinity();  ///< upper bound on dt [s]
  double momentum_tolerance = 1e-12;             ///< relative residual of the Crank-Nicolson solves
  int momentum_max_iterations = 5000;            ///< iteration cap of the Crank-Nicolson solves
  double pressure_tolerance = 1e-13;             ///< relative residual of the masked pressure solve
  int pressure_max_iterations = 2000;            ///< iteration cap of the masked pressure solve
  FftPlanning planning = FftPlanning::estimate;  ///< FFTW planning effort
  /// Solve the Crank-Nicolson systems with the direct FFT solver where the conditions allow it
  /// (constant viscosity, no mask, no outflow face normal to the component); CG otherwise.
  bool direct_momentum_solve = true;
  /// How a solid mask is solved (solid_mask.hpp): exact masked Krylov solves, or the immersed
  /// treatment with the box FFT solvers (about the cost of an unmasked step).
  SolidTreatment solid_treatment = SolidTreatment::exact;
  /// Immersed treatment: largest viscous number eta dt / (rho h_min^2) of the one-FFT-solve
  /// momentum increment; above it, FFT-preconditioned CG (immersed_momentum.hpp), (0, inf).
  double immersed_viscous_limit = 0.5;
  /// Implicit/explicit split of a shear-dependent viscosity (viscosity_field.hpp): local (2 D,
  /// conjugate gradients, any contrast) or constant (2 max(eta) L, FFT; mild contrasts only).
  ViscousSplitting viscous_splitting = ViscousSplitting::local;
  /// Check the residual of every direct (FFT) Crank-Nicolson solve (a debugging aid; costs one
  /// operator application per component and step).
  bool verify_direct_solves = false;
  /// Threads of one run: OpenMP on the element-wise stencil loops (advection, predictor,
  /// projection; parallel_loops.hpp) and FFTW's threads on the FFT solves, [1, 256]. Needs a
  /// build with OpenMP (CMake PROPPANT_OPENMP, or -fopenmp and FFTW's OpenMP library); results
  /// equal the serial run's to round-off (the loops bitwise, FFTW's threaded transforms to round-off).
  int threads = 1;
};

/// Diagnostics of the last step.
struct StepReport {
  double time_step = 0.0;       ///< dt [s]
  double courant = 0.0;         ///< max sum_a |u_a| dt / h_a [-]
  int momentum_iterations = 0;  ///< CG iterations, summed over components
  int pressure_iterations = 0;  ///< 0 for the direct FFT solve
  double solid_slip = 0.0;      ///< immersed treatment: max |u - u_solid| on solid faces after the step [m/s]
};

/// A forcing that does nothing (step(dt) without a hook).
struct NoForcing {
  template <class Flow>
  void operator()(Flow&, double) const {}
};

/// Reject a FlowParams outside its ranges (InvalidParameter naming the parameter and the range).
inline void validate(const FlowParams& p) {
  require_positive("IncompressibleFlow", "density", p.density);
  require_positive("IncompressibleFlow", "cfl_limit", p.cfl_limit);
  require_in_range("IncompressibleFlow", "cfl", p.cfl, 0.0, p.cfl_limit, Bound::open);
  if (!(p.max_time_step > 0.0))
    throw_invalid("IncompressibleFlow", "max_time_step", p.max_time_step, "(0, inf]");
  require_positive("IncompressibleFlow", "momentum_tolerance", p.momentum_tolerance);
  require_positive("IncompressibleFlow", "pressure_tolerance", p.pressure_tolerance);
  require_positive("IncompressibleFlow", "immersed_viscous_limit", p.immersed_viscous_limit);
  require_in_range("IncompressibleFlow", "momentum_max_iterations", p.momentum_max_iterations, 1, 1e9);
  require_in_range("IncompressibleFlow", "pressure_max_iterations", p.pressure_max_iterations, 1, 1e9);
  require_in_range("IncompressibleFlow", "threads", p.threads, 1, 256);
  if (p.threads > 1 && !openmp_available())
    throw_invalid("IncompressibleFlow", "threads", p.threads,
                  "{1} (this build has no OpenMP: build with -fopenmp)");
}

}  // namespace proppant::cfd
