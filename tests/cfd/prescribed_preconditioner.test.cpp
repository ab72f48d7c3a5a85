// The box-FFT preconditioner of the prescribed-velocity solve (detail/prescribed_preconditioner.hpp)
// against the Jacobi-preconditioned solve it may replace: the same answer to the solver tolerance,
// in fewer iterations, on a 3D box periodic in x and y with walls in z and a sphere's faces
// prescribed inside it (fixed inside, penalised in a shell: the fictitious domain's pattern).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {

struct Run {
  int iterations = 0;       // momentum CG iterations, all steps and components
  VelocityField u;          // after the steps
  std::vector<double> imp;  // impulses of component 0 in the last step
};

// A sphere of radius 5 h moving at (0.02, -0.01, 0.005) m/s in the middle of a 24^3 box: faces
// inside fixed (weight 1), faces in the shell r < R + 1.5 h penalised with weight falling from
// 0.95 to 0.05 (PrescribedWeighting::stencil, as the fictitious domain hands them over).
// mu dt / (rho h^2) = `viscous` (half of it is the preconditioner's beta eta / h^2).
Run run(double viscous, double fft_above) {
  const Index n = 24;
  const double h = 1.0 / n, mu = 1.0, rho = 1.0, dt = viscous * rho * h * h / mu;
  const MacGrid grid({n, n, n}, Vec3(1.0, 1.0, 1.0));
  BoxBoundary bc;
  bc.set_axis(2, NoSlipWall{});
  FlowParams p;
  p.density = rho;
  p.momentum_tolerance = 1e-12;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({mu}), p);
  flow.set_drive(MeanPressureGradient{Vec3(1.0, 0.0, 0.0)});
  const Vec3 centre(0.5 + 0.3 * h, 0.5 - 0.2 * h, 0.5 + 0.1 * h), vel(0.02, -0.01, 0.005);
  const double radius = 5.0 * h;
  PrescribedVelocity pv;
  pv.weighting = PrescribedWeighting::stencil;
  pv.fft_preconditioner_above = fft_above;
  for (int c = 0; c < 3; ++c)
    for (Index k = 0; k < n; ++k)
      for (Index j = 0; j < n; ++j)
        for (Index i = 0; i < n; ++i) {
          Vec3 x(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5, static_cast<double>(k) + 0.5);
          x[c] -= 0.5;
          x *= h;
          const double r = (x - centre).norm();
          if (r >= radius + 1.5 * h) continue;
          const double w = r <= radius ? 1.0 : std::clamp(0.95 - 0.9 * (r - radius) / (1.5 * h), 0.05, 0.95);
          pv.add(c, flow.velocity(c).linear(i, j, k), w, vel[c]);
        }
  flow.set_prescribed_velocity(pv);
  Run out;
  for (int s = 0; s < 3; ++s) {
    flow.step(dt);
    out.iterations += flow.last_step().momentum_iterations;
  }
  out.u = {flow.velocity(0), flow.velocity(1), flow.velocity(2)};
  out.imp = flow.prescribed_impulse(0);
  return out;
}

}  // namespace

TEST_CASE("The FFT-preconditioned prescribed-velocity solve matches Jacobi's in fewer iterations",
          "[cfd][prescribed]") {
  constexpr double never = std::numeric_limits<double>::infinity();
  for (const double viscous : {0.05, 4.0}) {
    const Run jacobi = run(viscous, never), fft = run(viscous, 0.0);
    double diff = 0.0, umax = 0.0;
    for (int c = 0; c < 3; ++c)
      for (Index q = 0; q < jacobi.u[c].storage_size(); ++q) {
        diff = std::max(diff, std::abs(jacobi.u[c][q] - fft.u[c][q]));
        umax = std::max(umax, std::abs(jacobi.u[c][q]));
      }
    double imp_diff = 0.0, imp_max = 0.0;
    REQUIRE(jacobi.imp.size() == fft.imp.size());
    for (std::size_t e = 0; e < jacobi.imp.size(); ++e) {
      imp_diff = std::max(imp_diff, std::abs(jacobi.imp[e] - fft.imp[e]));
      imp_max = std::max(imp_max, std::abs(jacobi.imp[e]));
    }
    INFO("viscous number " << viscous << ": iterations Jacobi " << jacobi.iterations << ", FFT "
                           << fft.iterations << "; max |u difference| " << diff << " of max |u| " << umax
                           << "; impulse difference " << imp_diff << " of " << imp_max);
    REQUIRE(umax > 1e-3);  // the flow is driven (the comparison is not between two zeros)
    // Both solves stop at ||r|| <= 1e-12 ||b||: the fields agree to about that times the
    // operator's condition number (below 1 + 6 * viscous / 2 after the Jacobi scaling).
    CHECK(diff <= 1e-9 * umax);
    CHECK(imp_diff <= 1e-7 * imp_max);
    CHECK(fft.iterations < jacobi.iterations);
  }
}
