// Verification of the incompressible flow engine against analytical flows.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "proppant/cfd.hpp"
#include "proppant/core/rng.hpp"
#include "proppant/correlations/slot_flow.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {

// A slot between no-slip walls normal to y, periodic in x and z (one cell each: the flow is 1D).
BoxBoundary periodic_slot() {
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  return bc;
}

template <class Flow>
double max_rel_error_profile(const Flow& flow, auto&& exact) {
  const auto& g = flow.grid();
  double err = 0.0, ref = 0.0;
  for (Index j = 0; j < g.cells(1); ++j) {
    const double y = g.cell_centre(0, j, 0)[1];
    err = std::max(err, std::abs(flow.velocity(0)(0, j, 0) - exact(y)));
    ref = std::max(ref, std::abs(exact(y)));
  }
  return err / ref;
}

}  // namespace

TEST_CASE("Newtonian plane Poiseuille flow matches the parabola (3.1, n = 1) to 1e-3 with 32 cells",
          "[cfd][poiseuille]") {
  // Reference: u(y) = G / (2 mu) y (W - y) (eq. 3.1 with n = 1). The MAC discretisation with the
  // mirrored wall ghost has the discrete steady solution u_exact + G h^2 / (8 mu), i.e. a relative
  // error of exactly (h / W)^2 = 9.77e-4 at 32 cells: below the 1e-3 target.
  const double width = 1.0e-3, mu = 1.0e-3, rho = 1000.0, mean = 0.01;
  // One cell along the periodic x and z axes (the flow is uniform there); their length only
  // enters the Courant number, so they are given the slot width.
  const MacGrid grid({1, 32, 1}, Vec3(width, width, width));
  rheology::Newtonian water({mu});
  FlowParams p;
  p.density = rho;
  IncompressibleFlow flow(grid, periodic_slot(), water, p);
  const double G = correlations::slot_pressure_gradient(mean, width, mu, 1.0);
  flow.set_drive(MeanPressureGradient{Vec3(G, 0, 0)});
  const double h = width / 32;
  const double dt = 4.0 * rho * h * h / mu;  // viscous number 4: CN keeps it stable
  for (int s = 0; s < 400; ++s) flow.step(dt);
  const double err = max_rel_error_profile(flow, [&](double y) { return G / (2 * mu) * y * (width - y); });
  CHECK(err <= 1e-3);
  CHECK_THAT(err, Catch::Matchers::WithinRel(1.0 / (32.0 * 32.0), 0.02));
  CHECK_THAT(flow.bulk_velocity(0), Catch::Matchers::WithinRel(mean, 2e-3));
  CHECK(flow.relative_divergence() <= 1e-10);
}

TEST_CASE("A power-law (n = 0.2) slot on a 3D grid with the adaptive step reaches profile (3.1) within 0.5 %",
          "[cfd][poiseuille][power-law][adaptive]") {
  // Issue 9, defect 2: with K = 0.1, n = 0.2 the viscosity-jump limit of the explicit transposed
  // stress gave stable_time_step() = 2e-9 s on this slot where the Courant limit is 3.4e-3 s.
  // The viscous term is now split so that it sets no limit (viscosity_field.hpp): the step is the
  // Courant limit (cfl = 0.5) and the run settles. Reference: (3.1) with u_max from (3.10)
  // (correlations/slot_flow.hpp); at 64 cells the steady discretisation error is 0.33 % of u_max
  // (the 1D test below), so 0.5 % is the target with that margin. The slot of the
  // dissertation (W = 1 mm, <u> = 0.125 m/s, water density), 4 x 64 x 4 cells, x and z periodic.
  const double width = 1e-3, mean = 0.125, n = 0.2;
  const MacGrid grid({4, 64, 4}, Vec3(4e-3, width, 4e-3));
  FlowParams p;
  p.density = 1000.0;
  IncompressibleFlow flow(grid, periodic_slot(), rheology::PowerLaw({0.1, n, 1e-3}), p);
  flow.set_drive(FlowRateControl{0, mean});
  for (int s = 0; s < 300; ++s) flow.step();
  const double umax = correlations::slot_max_over_mean_velocity(n) * mean;
  double err = 0.0;
  for (Index k = 0; k < 4; ++k)
    for (Index j = 0; j < 64; ++j)
      for (Index i = 0; i < 4; ++i) {
        const double y = grid.cell_centre(i, j, k)[1];
        err = std::max(err,
                       std::abs(flow.velocity(0)(i, j, k) - correlations::slot_velocity(y, width, umax, n)));
      }
  INFO("t = " << flow.time() << " s after 300 steps, dt = " << flow.last_step().time_step
              << " s, error / u_max = " << err / umax);
  CHECK(err / umax <= 0.005);
  CHECK_THAT(flow.last_step().courant, Catch::Matchers::WithinRel(0.5, 1e-6));  // the Courant limit
  CHECK(flow.relative_divergence() <= 1e-10);
}

TEST_CASE("The adaptive step of a power-law slot ignores a one-cell periodic axis",
          "[cfd][power-law][adaptive]") {
  // Issue 9, defect 2: a trivial axis (one periodic cell) was counted in the viscous limit. On the
  // 4 x 64 x 1 slot the step must be the Courant limit of the x velocity alone, however thin z.
  const double width = 1e-3, mean = 0.125;
  const MacGrid grid({4, 64, 1}, Vec3(4e-3, width, 1e-6));
  FlowParams p;
  p.density = 1000.0;
  IncompressibleFlow flow(grid, periodic_slot(), rheology::PowerLaw({0.1, 0.2, 1e-3}), p);
  flow.set_drive(FlowRateControl{0, mean});
  for (int s = 0; s < 20; ++s) flow.step();
  double umax = 0.0;
  for (Index j = 0; j < 64; ++j)
    for (Index i = 0; i < 4; ++i) umax = std::max(umax, std::abs(flow.velocity(0)(i, j, 0)));
  CHECK_THAT(flow.stable_time_step(), Catch::Matchers::WithinRel(0.5 * 1e-3 / umax, 1e-9));
}

TEST_CASE("Power-law Poiseuille flow reproduces profile (3.1) and u_max/<u> (3.10) within 1 % at 64 cells",
          "[cfd][poiseuille][power-law]") {
  // Reference: eq. (3.1) and (3.10) (correlations/slot_flow.hpp, verified there by quadrature),
  // and the wall force balance -dp/dx = (K/B)[(1/n + 1) u_max / B]^n. Tolerance 1 %: the issue's
  // target; the near-wall one-sided shear-rate estimate (2 u_0 / h) is first order there.
  const double width = 1.0, mean = 1.0;
  for (double n : {0.2, 0.5}) {
    const MacGrid grid({1, 64, 1}, Vec3(width, width, width));
    rheology::PowerLaw fluid({1.0, n, 1e-3});
    FlowParams p;
    p.density = 1.0;
    IncompressibleFlow flow(grid, periodic_slot(), fluid, p);
    flow.set_drive(FlowRateControl{0, mean});
    for (int s = 0; s < 1500; ++s) flow.step(0.02);
    const double ratio = correlations::slot_max_over_mean_velocity(n);
    double umax = 0.0;
    for (Index j = 0; j < 64; ++j) umax = std::max(umax, flow.velocity(0)(0, j, 0));
    // The centre plane lies on a cell face; the nearest centres sit h/2 off it, where the exact
    // profile differs from u_max by (1/64)^(1/n+1) < 2e-4 (negligible against 1 %).
    const double umax_measured = umax;
    INFO("n = " << n);
    CHECK_THAT(umax_measured / flow.bulk_velocity(0), Catch::Matchers::WithinRel(ratio, 0.01));
    const double err = max_rel_error_profile(
        flow, [&](double y) { return correlations::slot_velocity(y, width, ratio * mean, n); });
    CHECK(err <= 0.01);
    CHECK_THAT(flow.driving_pressure_gradient()[0],
               Catch::Matchers::WithinRel(correlations::slot_pressure_gradient(mean, width, 1.0, n), 0.01));
  }
}

namespace {
// Taylor-Green cells on [0, 2 pi / kx] x [0, 2 pi / ky] (periodic), nu = eta / rho: the stream
// function psi = (1/ky) sin(kx x) sin(ky y) has vorticity (kx^2 + ky^2) psi, so advection is a
// pure gradient and u = sin(kx x) cos(ky y) e^{-lambda t}, v = -(kx/ky) cos(kx x) sin(ky y)
// e^{-lambda t}, lambda = nu (kx^2 + ky^2), is exact (kx = ky = 1: the classic vortex).
struct TaylorGreen {
  double nu;
  double kx = 1.0, ky = 1.0;
  Vec3 operator()(const Vec3& x, double t) const {
    const double d = std::exp(-nu * (kx * kx + ky * ky) * t);
    return Vec3(std::sin(kx * x[0]) * std::cos(ky * x[1]) * d,
                -kx / ky * std::cos(kx * x[0]) * std::sin(ky * x[1]) * d, 0.0);
  }
};

using TgFlow = IncompressibleFlow<rheology::Newtonian>;

// n x n cells over one period in each direction (ky != kx: anisotropic spacing).
TgFlow make_tg(Index n, const TaylorGreen& tg) {
  const MacGrid grid({n, n, 1}, Vec3(2 * pi / tg.kx, 2 * pi / tg.ky, 2 * pi / static_cast<double>(n)));
  FlowParams p;
  p.density = 1.0;
  TgFlow flow(grid, BoxBoundary{}, rheology::Newtonian({tg.nu}), p);
  flow.set_velocity([&](const Vec3& x) { return tg(x, 0.0); });
  return flow;
}
TgFlow make_tg(Index n, double nu) { return make_tg(n, TaylorGreen{nu}); }

// Both observed orders of a three-level refinement (errors halving h or dt) must be >= 1.9.
void check_second_order(const std::vector<double>& errs) {
  REQUIRE(errs.size() == 3);
  const double order1 = std::log2(errs[0] / errs[1]);
  const double order2 = std::log2(errs[1] / errs[2]);
  INFO("errors " << errs[0] << " " << errs[1] << " " << errs[2] << " orders " << order1 << " " << order2);
  CHECK(order1 >= 1.9);
  CHECK(order2 >= 1.9);
}

double tg_error(const TgFlow& flow, const TgFlow* ref, const TaylorGreen& tg) {
  const auto& g = flow.grid();
  double err = 0.0;
  for (int c = 0; c < 2; ++c)
    for (Index j = 0; j < g.cells(1); ++j)
      for (Index i = 0; i < g.cells(0); ++i) {
        const double v = flow.velocity(c)(i, j, 0);
        const double e = ref ? ref->velocity(c)(i, j, 0) : tg(g.face_centre(c, i, j, 0), flow.time())[c];
        err = std::max(err, std::abs(v - e));
      }
  return err;
}
double tg_error(const TgFlow& flow, const TgFlow* ref, double nu) {
  return tg_error(flow, ref, TaylorGreen{nu});
}
}  // namespace

TEST_CASE("Taylor-Green vortex converges at second order in space", "[cfd][taylor-green][convergence]") {
  // Reference: the exact decaying Taylor-Green solution. dt is tied to h (fixed Courant number),
  // so the combined error must fall as h^2; the measured order must be >= 1.9.
  const double nu = 0.05, t_end = 1.0;
  std::vector<double> errs;
  for (Index n : {16, 32, 64}) {
    auto flow = make_tg(n, nu);
    const double dt = 0.2 * (2 * pi / static_cast<double>(n));
    const int steps = static_cast<int>(std::lround(t_end / dt));
    for (int s = 0; s < steps; ++s) flow.step(t_end / steps);
    errs.push_back(tg_error(flow, nullptr, nu));
    CHECK(flow.relative_divergence() <= 1e-10);
  }
  check_second_order(errs);
}

TEST_CASE("Taylor-Green vortex converges at second order in time", "[cfd][taylor-green][convergence]") {
  // Reference: the same grid run with dt/32 (the spatial error cancels); order from dt halving.
  const double nu = 0.05, t_end = 1.0;
  const Index n = 32;
  auto run = [&](int steps) {
    auto flow = make_tg(n, nu);
    for (int s = 0; s < steps; ++s) flow.step(t_end / steps);
    return flow;
  };
  const auto ref = run(512);
  const std::vector<int> counts{16, 32, 64};  // Courant numbers 0.64 ... 0.16
  std::vector<double> errs;
  for (int s : counts) errs.push_back(tg_error(run(s), &ref, nu));
  check_second_order(errs);
}

TEST_CASE("Taylor-Green cells on an anisotropic grid (h_y = 2 h_x, k_x != k_y) converge at second order",
          "[cfd][taylor-green][convergence]") {
  // Reference: the exact decaying cells of TaylorGreen with k_x = 1, k_y = 1/2 on [0, 2 pi] x
  // [0, 4 pi], n x n cells, so h_y = 2 h_x; dt ~ h. The measured order must be >= 1.9, as on the
  // square grid.
  const TaylorGreen tg{0.05, 1.0, 0.5};
  const double t_end = 1.0;
  std::vector<double> errs;
  for (Index n : {16, 32, 64}) {
    auto flow = make_tg(n, tg);
    const int steps = static_cast<int>(std::lround(t_end / (0.2 * 2 * pi / static_cast<double>(n))));
    for (int s = 0; s < steps; ++s) flow.step(t_end / steps);
    errs.push_back(tg_error(flow, nullptr, tg));
    CHECK(flow.relative_divergence() <= 1e-10);
  }
  check_second_order(errs);
}

TEST_CASE("Flow engine rejects bad input with messages naming component, parameter, value and range",
          "[cfd][errors]") {
  const MacGrid grid({4, 4, 4}, Vec3(1, 1, 1));
  CHECK_THROWS_WITH(MacGrid({0, 4, 4}, Vec3(1, 1, 1)), "MacGrid: cells_x = 0 is outside [1, inf)");
  CHECK_THROWS_WITH(MacGrid({4, 4, 4}, Vec3(1, -2, 1)), "MacGrid: length_y = -2 is outside (0, inf)");
  CHECK_THROWS_WITH(rheology::Newtonian({0.0}), "Newtonian: viscosity = 0 is outside (0, inf)");
  CHECK_THROWS_WITH(rheology::PowerLaw({0.1, -0.5, 1e-3}), "PowerLaw: flow_index = -0.5 is outside (0, inf)");
  BoxBoundary lone;
  lone.set(Face::x_high, NoSlipWall{});
  CHECK_THROWS_WITH(
      IncompressibleFlow(grid, lone, rheology::Newtonian{}),
      "BoxBoundary: face x_low is periodic but its partner face is not; periodic faces come in pairs");
  FlowParams bad;
  bad.density = -1;
  CHECK_THROWS_WITH(IncompressibleFlow(grid, BoxBoundary{}, rheology::Newtonian{}, bad),
                    "IncompressibleFlow: density = -1 is outside (0, inf)");
  CHECK_THROWS_WITH(
      SolidMask(grid, [](const Vec3&) { return -1.0; }),
      "SolidMask: fluid cell count = 0 is outside [1, inf) (the signed distance leaves no fluid)");
}

TEST_CASE("Grid-allocating constructors refuse a grid the machine cannot hold, naming the grid and the bytes",
          "[cfd][errors][memory]") {
  // Issue 9, defect 6: example_04_cavity --n 100000 died in std::bad_alloc. The estimate is made
  // before any field is allocated (core/memory.hpp compares it with the physical memory).
  const MacGrid huge({100000, 100000, 1}, Vec3(1, 1, 1e-5));
  CHECK_THROWS_AS(IncompressibleFlow(huge, BoxBoundary{}, rheology::Newtonian{}), InvalidParameter);
  CHECK_THROWS_WITH(
      IncompressibleFlow(huge, BoxBoundary{}, rheology::Newtonian{}),
      Catch::Matchers::StartsWith("IncompressibleFlow: a 100000 x 100000 x 1 grid needs 6.72036e+12 "
                                  "bytes, more than this machine's"));
  CHECK_THROWS_WITH(
      FftPoissonSolver({100000, 100000, 100}, {1.0, 1.0, 1.0},
                       {PoissonAxis::periodic, PoissonAxis::periodic, PoissonAxis::periodic}),
      Catch::Matchers::StartsWith("FftPoissonSolver: a 100000 x 100000 x 100 transform needs 1.6e+13 bytes"));
  CHECK_THROWS_WITH(SolidMask(MacGrid({100000, 100000, 100}, Vec3(1, 1, 1)), [](const Vec3&) { return 1.0; }),
                    Catch::Matchers::StartsWith("SolidMask: a 100000 x 100000 x 100 grid needs 1e+12 bytes"));
}

TEST_CASE("A closed box whose boundary fluxes do not balance is rejected, naming the faces and the imbalance",
          "[cfd][errors][porous]") {
  // Issue 9, defect 3: with no open face the projection is a pure-Neumann problem and silently
  // dropped a net inflow (a periodic slot with PorousWall{0.01} ended with relative divergence
  // 6.3e-3 and no error).
  const MacGrid grid({4, 8, 4}, Vec3(1, 1, 1));
  BoxBoundary leaky;
  leaky.set_axis(1, PorousWall{0.01});
  CHECK_THROWS_MATCHES(
      IncompressibleFlow(grid, leaky, rheology::Newtonian{}), InvalidParameter,
      Catch::Matchers::Message(
          "IncompressibleFlow: the boundary fluxes do not balance and no face is open (Outflow or "
          "ConstantPressure): net inflow -0.02 m^3/s (inflow per face: y_low -0.01 y_high -0.01 "
          "m^3/s); the projection would drop it. Balance the inflow, leak and wall velocities, or "
          "open a face"));
  // Balanced: the same through-flow prescribed on both x faces, or an outlet that can take it.
  BoxBoundary through;
  through.set_axis(0, Inflow{[](const Vec3& x, double) { return Vec3(x[1] * (1 - x[1]), 0, 0); }})
      .set_axis(1, NoSlipWall{});
  CHECK_NOTHROW(IncompressibleFlow(grid, through, rheology::Newtonian{}));
  BoxBoundary open = leaky;
  open.set_axis(0, Outflow{});
  CHECK_NOTHROW(IncompressibleFlow(grid, open, rheology::Newtonian{}));
}

TEST_CASE("A momentum solve capped below the iterations it needs throws ConvergenceError",
          "[cfd][errors][krylov]") {
  // Issue 9, defect 5: the conjugate-gradient Crank-Nicolson solve accepted a residual up to 10x
  // its tolerance without a word. One CG component (u; v is at rest, w along a trivial axis): the
  // uncapped step needs N iterations, and every cap below N must throw.
  const MacGrid grid({1, 32, 1}, Vec3(1, 1, 1));
  FlowParams p;
  p.density = 1.0;
  p.direct_momentum_solve = false;
  p.momentum_tolerance = 1e-8;
  auto make = [&](int cap) {
    FlowParams q = p;
    q.momentum_max_iterations = cap;
    IncompressibleFlow flow(grid, periodic_slot(), rheology::Newtonian({0.1}), q);
    Rng rng(11);  // every mode of the 1D operator present: CG needs many iterations
    flow.set_velocity([&](const Vec3&) { return Vec3(rng.uniform(-1, 1), 0, 0); });
    return flow;
  };
  auto free_run = make(5000);
  free_run.step(0.05);
  const int needed = free_run.last_step().momentum_iterations;
  REQUIRE(needed > 2);
  for (int cap = 1; cap < needed; ++cap) {
    auto capped = make(cap);
    INFO("cap " << cap << " of " << needed << " needed iterations");
    CHECK_THROWS_AS(capped.step(0.05), ConvergenceError);
  }
  auto exact_cap = make(needed);
  CHECK_NOTHROW(exact_cap.step(0.05));
}

TEST_CASE("The direct Crank-Nicolson solves pass their residual check on a 3D box with walls and inflow",
          "[cfd][fft][debug]") {
  // Issue 9, defect 5: the PROPPANT_DEBUG_FFT block did not compile. It is now a run-time check
  // (FlowParams::verify_direct_solves) that throws ConvergenceError when a direct solve leaves a
  // residual above 1e-10; here every component is solved directly (walls on y, moving lid on z,
  // x periodic) and the check must pass.
  const MacGrid grid({8, 6, 5}, Vec3(1, 1, 1));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{}).set(Face::z_low, NoSlipWall{}).set(Face::z_high, MovingWall{Vec3(1, 0.5, 0)});
  FlowParams p;
  p.density = 1.0;
  p.verify_direct_solves = true;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({0.05}), p);
  CHECK_NOTHROW([&] {
    for (int s = 0; s < 10; ++s) flow.step();
  }());
  CHECK(flow.last_step().momentum_iterations == 0);  // all direct
}

TEST_CASE(
    "Flow engine stops with an InstabilityError naming field, face and time when the CFL limit is exceeded",
    "[cfd][errors][monitor]") {
  const MacGrid grid({8, 8, 1}, Vec3(1, 1, 0.125));
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, BoxBoundary{}, rheology::Newtonian({1e-3}), p);
  flow.set_velocity([](const Vec3& x) { return Vec3(1.0 + 0.1 * std::sin(2 * pi * x[1]), 0, 0); });
  CHECK_THROWS_AS(flow.step(1.0), InstabilityError);
  CHECK_THROWS_WITH(flow.step(1.0), Catch::Matchers::Contains("Courant number") &&
                                        Catch::Matchers::Contains("at face") &&
                                        Catch::Matchers::Contains("t = "));
}

TEST_CASE("Flow engine stops with an InstabilityError naming the non-finite field, its face and the time",
          "[cfd][errors][monitor]") {
  const MacGrid grid({8, 8, 1}, Vec3(1, 1, 0.125));
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, BoxBoundary{}, rheology::Newtonian({1e-3}), p);
  flow.velocity(1)(3, 4, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(flow.step(1e-3), Catch::Matchers::StartsWith("IncompressibleFlow: velocity ") &&
                                         Catch::Matchers::Contains("is not finite at face (") &&
                                         Catch::Matchers::Contains("at t = 0.001 s (step 1)"));
}

TEST_CASE("Laminar square-duct flow converges at second order to the series solution",
          "[cfd][duct][convergence]") {
  // Reference: fully developed flow in a rectangular duct |y| <= a, |z| <= b (White, Viscous
  // Fluid Flow, 3rd ed., eq. 3-48):
  //   u = 16 a^2 G / (mu pi^3) sum_{i odd} (-1)^((i-1)/2) [1 - cosh(i pi z / 2a) / cosh(i pi b / 2a)]
  //       cos(i pi y / 2a) / i^3.
  // A 3D check of walls on two axes (tangential ghosts along y and z). Order from 16 and 32 cells.
  const double a = 0.5, mu = 1.0, G = 1.0;
  auto exact = [&](double y, double z) {
    double s = 0.0;
    for (int i = 1; i < 80; i += 2) {
      const double k = i * pi / (2 * a);
      s += ((i / 2) % 2 == 0 ? 1.0 : -1.0) * (1.0 - std::cosh(k * z) / std::cosh(k * a)) * std::cos(k * y) /
           (i * i * i);
    }
    return 16 * a * a * G / (mu * pi * pi * pi) * s;
  };
  std::vector<double> errs;
  for (Index n : {16, 32}) {
    const MacGrid grid({1, n, n}, Vec3(1.0, 2 * a, 2 * a), Vec3(0.0, -a, -a));
    BoxBoundary bc;
    bc.set_axis(1, NoSlipWall{}).set_axis(2, NoSlipWall{});
    FlowParams p;
    p.density = 1.0;
    IncompressibleFlow flow(grid, bc, rheology::Newtonian({mu}), p);
    flow.set_drive(MeanPressureGradient{Vec3(G, 0, 0)});
    const double h = 2 * a / static_cast<double>(n);
    for (int s = 0; s < 40 * n; ++s) flow.step(2.0 * h * h / mu);  // t = 1.6-3.2 viscous times
    double err = 0.0;
    for (Index k = 0; k < n; ++k)
      for (Index j = 0; j < n; ++j) {
        const Vec3 x = grid.face_centre(0, 0, j, k);
        err = std::max(err, std::abs(flow.velocity(0)(0, j, k) - exact(x[1], x[2])));
      }
    errs.push_back(err / exact(0.0, 0.0));
  }
  const double order = std::log2(errs[0] / errs[1]);
  INFO("relative errors " << errs[0] << ", " << errs[1] << "; order " << order);
  CHECK(order >= 1.9);
  CHECK(errs[1] <= 2e-3);
}

namespace {
// Power-law (n = 0.5) shear flow between a fixed wall (y = 0) and a moving lid (y = 1, speed 1),
// periodic in x, perturbed by the divergence-free mode of psi = A sin^2(pi y) sin(2 pi x) / (2 pi):
// the shear rate stays near 1 (never at the cut-off), and the viscosity varies in x and y, so
// both the implicit div(eta grad u) and the explicit div(eta grad u^T) carry time-varying eta.
using PlFlow = IncompressibleFlow<rheology::PowerLaw>;

PlFlow make_perturbed_couette(Index n) {
  const MacGrid grid({n, n, 1}, Vec3(1.0, 1.0, 1.0 / static_cast<double>(n)));
  BoxBoundary bc;
  bc.set(Face::y_low, NoSlipWall{});
  bc.set(Face::y_high, MovingWall{Vec3(1.0, 0.0, 0.0)});
  FlowParams p;
  p.density = 1.0;
  PlFlow flow(grid, bc, rheology::PowerLaw({0.05, 0.5, 1e-3}), p);
  const double a = 0.3;
  flow.set_velocity([&](const Vec3& x) {
    const double sx = std::sin(2 * pi * x[0]), cx = std::cos(2 * pi * x[0]);
    const double sy = std::sin(pi * x[1]);
    return Vec3(x[1] + a * sy * std::cos(pi * x[1]) * sx, -a * sy * sy * cx, 0.0);  // (d_y psi, -d_x psi)
  });
  flow.project(1.0);
  return flow;
}

double max_velocity_difference(const PlFlow& a, const PlFlow& b) {
  const auto& g = a.grid();
  double err = 0.0;
  for (int c = 0; c < 2; ++c)
    for (Index j = 0; j < g.cells(1); ++j)
      for (Index i = 0; i < g.cells(0); ++i)
        err = std::max(err, std::abs(a.velocity(c)(i, j, 0) - b.velocity(c)(i, j, 0)));
  return err;
}
}  // namespace

TEST_CASE("Power-law flow with time-varying viscosity converges at second order in time",
          "[cfd][power-law][convergence]") {
  // Reference: the same grid run with 32x more steps (the spatial error cancels). The viscosity
  // is evaluated from the velocity extrapolated to t^{n+1/2} (a lagged eta^n would make the
  // scheme first order); the measured order must be >= 1.9, as for the Newtonian Taylor-Green.
  const Index n = 32;
  const double t_end = 0.25;
  auto run = [&](int steps) {
    auto flow = make_perturbed_couette(n);
    for (int s = 0; s < steps; ++s) flow.step(t_end / steps);
    return flow;
  };
  const auto ref = run(1024);
  std::vector<double> errs;
  for (int s : {16, 32, 64}) errs.push_back(max_velocity_difference(run(s), ref));
  check_second_order(errs);
}
