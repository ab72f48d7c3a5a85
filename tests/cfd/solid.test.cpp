// The solid of the flow engine as the coupling layer uses it: a mask replaced between steps
// (static geometry, a body that moves), the immersed treatment (box FFT solves) against the exact
// one (masked Krylov solves), and Galilean invariance of a moving sphere against the Zick & Homsy
// simple-cubic-array drag.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
using Flow = IncompressibleFlow<rheology::Newtonian>;

// Zick & Homsy (1982), J. Fluid Mech. 115:13-26, Table 2: simple cubic array, solid fraction
// 0.125, K = F / (6 pi mu a U) = 4.292 (sphere radius a = 0.3102 L).
constexpr double zick_homsy_k = 4.292;
const double sphere_radius = std::cbrt(3.0 * 0.125 / (4.0 * pi));

// The periodic unit cell's sphere centred at c (nearest periodic image).
SolidMask sphere_mask(const MacGrid& grid, const Vec3& c) {
  return SolidMask(grid, [c](const Vec3& x) {
    Vec3 d = x - c;
    for (int a = 0; a < 3; ++a) d[a] -= std::round(d[a]);
    return d.norm() - sphere_radius;
  });
}

// Superficial velocity: the mean of u_x over every x face, fluid and solid.
double superficial_velocity(const Flow& f) {
  const MacGrid& g = f.grid();
  double s = 0.0;
  for (Index k = 0; k < g.cells(2); ++k)
    for (Index j = 0; j < g.cells(1); ++j)
      for (Index i = 0; i < g.cells(0); ++i) s += f.velocity(0)(i, j, k);
  return s / static_cast<double>(g.cell_count());
}

// max |div u| over every cell, solid ones included, relative to max |u| / h.
double divergence_everywhere(const Flow& f) {
  const MacGrid& g = f.grid();
  double dmax = 0.0, umax = 0.0;
  for (Index k = 0; k < g.cells(2); ++k)
    for (Index j = 0; j < g.cells(1); ++j)
      for (Index i = 0; i < g.cells(0); ++i) {
        double d = 0.0;
        for (int a = 0; a < 3; ++a) {
          std::array<Index, 3> hi{i, j, k};
          hi[a] += 1;
          d += (f.velocity(a)(hi[0], hi[1], hi[2]) - f.velocity(a)(i, j, k)) / g.spacing(a);
          umax = std::max(umax, std::abs(f.velocity(a)(i, j, k)));
        }
        dmax = std::max(dmax, std::abs(d));
      }
  return dmax * g.spacing(0) / umax;
}

// K of the fixed sphere at centre c, Stokes regime (mu = rho = 1, G = 1; Re ~ 0.01), steady.
double fixed_sphere_k(Index n, const Vec3& c, SolidTreatment treatment, double dt,
                      int* iterations = nullptr) {
  const MacGrid grid({n, n, n}, Vec3(1.0, 1.0, 1.0));
  FlowParams p;
  p.density = 1.0;
  p.solid_treatment = treatment;
  Flow flow(grid, BoxBoundary{}, rheology::Newtonian({1.0}), p, sphere_mask(grid, c));
  flow.set_drive(MeanPressureGradient{Vec3(1.0, 0.0, 0.0)});
  const long steps = std::lround(1.2 / dt);  // viscous time L^2 / nu = 1: steady to 1e-6
  for (long s = 0; s < steps; ++s) flow.step(dt);
  if (iterations) *iterations = flow.last_step().momentum_iterations;
  CHECK(divergence_everywhere(flow) <= 1e-12);
  return 1.0 / (6.0 * pi * sphere_radius * superficial_velocity(flow));
}
}  // namespace

TEST_CASE("The immersed treatment of a masked sphere array reaches the exact treatment's steady state",
          "[cfd][solid][immersed][sphere-array]") {
  // Same masked discretisation, different solvers: the steady states must agree to the solvers'
  // tolerances. 16^3 (a/h = 5): the one-FFT-solve increment at nu dt / h^2 = 0.41 (below the
  // 0.5 limit: no CG iteration) and the FFT-preconditioned CG above it (nu dt / h^2 = 5.1).
  const Vec3 c(0.5, 0.5, 0.5);
  const double k_exact = fixed_sphere_k(16, c, SolidTreatment::exact, 0.02);
  int its_fast = -1, its_cg = -1;
  const double k_fast = fixed_sphere_k(16, c, SolidTreatment::immersed, 0.0016, &its_fast);
  const double k_cg = fixed_sphere_k(16, c, SolidTreatment::immersed, 0.02, &its_cg);
  INFO("K exact " << k_exact << ", immersed one-solve " << k_fast << ", immersed CG " << k_cg);
  CHECK(its_fast == 0);
  CHECK(its_cg > 0);
  CHECK_THAT(k_fast, Catch::Matchers::WithinRel(k_exact, 1e-6));
  CHECK_THAT(k_cg, Catch::Matchers::WithinRel(k_exact, 1e-6));
  // At a/h = 7.4 the immersed treatment gives the Zick & Homsy value within the 2 % of the
  // exact treatment's test (tests/cfd/sphere_array.test.cpp: +0.4 % there).
  const double k24 = fixed_sphere_k(24, c, SolidTreatment::immersed, 0.02);
  INFO("K immersed 24^3 " << k24);
  CHECK_THAT(k24, Catch::Matchers::WithinRel(zick_homsy_k, 0.02));
}

TEST_CASE("A sphere moving through a periodic box has the drag of the fixed sphere (Galilean check)",
          "[cfd][solid][moving][sphere-array]") {
  // The sphere moves at V along x through fluid driven by the mean gradient G = 1; the mask and
  // the solid velocity are replaced every step. In the sphere's frame this is the fixed array,
  // so the relative superficial velocity U - V must be the fixed sphere's U at the same position
  // of the staircase sphere in the grid (Stokes flow is quasi-steady: Re ~ 0.01), and its mean
  // over one cell of travel is the array drag of a sphere that samples every sub-cell position:
  // Zick & Homsy's K within 1 % already at a/h = 5 (the staircase K at a fixed position varies
  // 4.12-4.43 with the sub-cell offset, 3.96 on the grid's symmetry point).
  const Index n = 16;
  const double dt = 0.02, travel_time = 3.0;  // one cell per 3 viscous times
  const double v = -(1.0 / static_cast<double>(n)) / travel_time;
  const long per_cell = std::lround(travel_time / dt);
  const MacGrid grid({n, n, n}, Vec3(1.0, 1.0, 1.0));
  for (const SolidTreatment treatment : {SolidTreatment::exact, SolidTreatment::immersed}) {
    const bool exact = treatment == SolidTreatment::exact;
    INFO((exact ? "exact" : "immersed") << " treatment");
    FlowParams p;
    p.density = 1.0;
    p.solid_treatment = treatment;
    Flow flow(grid, BoxBoundary{}, rheology::Newtonian({1.0}), p);
    flow.set_drive(MeanPressureGradient{Vec3(1.0, 0.0, 0.0)});
    double mean_rel = 0.0, worst_div = 0.0, worst_hold = 0.0, worst_slip = 0.0, mean_slip = 0.0;
    std::vector<std::pair<double, double>> samples;  // (shift in cells, U - V)
    for (long s = 0; s < 2 * per_cell; ++s) {
      const double t = static_cast<double>(s + 1) * dt;
      flow.set_solid_mask(sphere_mask(grid, Vec3(0.5 + v * t, 0.5, 0.5)),
                          [v](const Vec3&) { return Vec3(v, 0.0, 0.0); });
      flow.step(dt);
      worst_div = std::max(worst_div, divergence_everywhere(flow));
      worst_slip = std::max(worst_slip, flow.last_step().solid_slip);
      mean_slip += flow.last_step().solid_slip / static_cast<double>(2 * per_cell);
      if (exact) {
        for (Index k = 0; k < n; ++k)
          for (Index j = 0; j < n; ++j)
            for (Index i = 0; i < n; ++i)
              if (!flow.is_fluid_face(0, i, j, k) &&
                  (flow.is_solid_cell(i, j, k) || flow.is_solid_cell((i + n - 1) % n, j, k)))
                worst_hold = std::max(worst_hold, std::abs(flow.velocity(0)(i, j, k) - v));
      }
      const double rel = superficial_velocity(flow) - v;
      if (s >= per_cell) mean_rel += rel / static_cast<double>(per_cell);
      const long in_cell = (s + 1) % per_cell;
      if (s >= per_cell && (in_cell == per_cell / 4 || in_cell == 3 * per_cell / 4))
        samples.emplace_back(-v * t * static_cast<double>(n), rel);
    }
    CHECK(worst_div <= 1e-12);
    if (exact) {
      CHECK(worst_hold == 0.0);  // the solid velocity is held exactly
      CHECK(worst_slip == 0.0);
    } else {
      // The box projection leaves the slip dt grad(phi) / rho on the solid faces: small against V.
      INFO("max slip / |V| = " << worst_slip / std::abs(v) << ", mean " << mean_slip / std::abs(v));
      CHECK(worst_slip > 0.0);
      CHECK(mean_slip <= 0.1 * std::abs(v));
      WARN("immersed moving sphere: slip on the solid faces after the step, max "
           << worst_slip / std::abs(v) << " |V|, mean " << mean_slip / std::abs(v) << " |V|");
    }
    for (const auto& [shift, rel] : samples) {
      const double u_fixed =
          1.0 / (6.0 * pi * sphere_radius *
                 fixed_sphere_k(n, Vec3(0.5 - shift / static_cast<double>(n), 0.5, 0.5), treatment, dt));
      INFO("shift " << shift << " cells: U - V = " << rel << ", fixed sphere U = " << u_fixed);
      CHECK_THAT(rel, Catch::Matchers::WithinRel(u_fixed, 1e-3));
    }
    const double k_mean = 1.0 / (6.0 * pi * sphere_radius * mean_rel);
    INFO("K averaged over one cell of travel = " << k_mean);
    CHECK_THAT(k_mean, Catch::Matchers::WithinRel(zick_homsy_k, 0.01));
  }
}

TEST_CASE("A mask replaced between steps keeps the flow state, a later static mask gives the same flow",
          "[cfd][solid][mask-update]") {
  const Index n = 16;
  const MacGrid grid({n, n, n}, Vec3(1.0, 1.0, 1.0));
  const Vec3 c(0.5, 0.5, 0.5);
  FlowParams p;
  p.density = 1.0;
  for (const SolidTreatment treatment : {SolidTreatment::exact, SolidTreatment::immersed}) {
    INFO((treatment == SolidTreatment::exact ? "exact" : "immersed") << " treatment");
    p.solid_treatment = treatment;
    // Re-installing the same mask mid-run changes nothing: pressure, AB2 history, controller kept.
    Flow a(grid, BoxBoundary{}, rheology::Newtonian({1.0}), p, sphere_mask(grid, c));
    Flow b(grid, BoxBoundary{}, rheology::Newtonian({1.0}), p, sphere_mask(grid, c));
    for (Flow* f : {&a, &b}) f->set_drive(FlowRateControl{0, 0.05});
    for (int s = 0; s < 5; ++s) {
      a.step(0.02);
      b.step(0.02);
    }
    b.set_solid_mask(sphere_mask(grid, c));
    for (int s = 0; s < 5; ++s) {
      a.step(0.02);
      b.step(0.02);
    }
    double diff = 0.0;
    for (int k = 0; k < 3; ++k)
      for (Index q = 0; q < a.velocity(k).storage_size(); ++q)
        diff = std::max(diff, std::abs(a.velocity(k)[q] - b.velocity(k)[q]));
    for (Index q = 0; q < a.pressure().storage_size(); ++q)
      diff = std::max(diff, std::abs(a.pressure()[q] - b.pressure()[q]));
    CHECK(diff == 0.0);
    CHECK(a.driving_pressure_gradient()[0] == b.driving_pressure_gradient()[0]);
    // An engine built without a solid and given the sphere later reaches the steady state of the
    // engine built with it (same plans, no rebuild).
    Flow late(grid, BoxBoundary{}, rheology::Newtonian({1.0}), p);
    late.set_drive(MeanPressureGradient{Vec3(1.0, 0.0, 0.0)});
    for (int s = 0; s < 3; ++s) late.step(0.02);
    late.set_solid_mask(sphere_mask(grid, c));
    for (int s = 0; s < 90; ++s) late.step(0.02);
    const double k_late = 1.0 / (6.0 * pi * sphere_radius * superficial_velocity(late));
    CHECK_THAT(k_late, Catch::Matchers::WithinRel(fixed_sphere_k(n, c, treatment, 0.02), 1e-5));
  }
}

TEST_CASE("set_solid_mask rejects a mask made for another grid", "[cfd][solid][errors]") {
  const MacGrid grid({8, 8, 8}, Vec3(1.0, 1.0, 1.0));
  const MacGrid other({8, 8, 4}, Vec3(1.0, 1.0, 1.0));
  Flow flow(grid, BoxBoundary{}, rheology::Newtonian({1.0}));
  CHECK_THROWS_WITH(flow.set_solid_mask(sphere_mask(other, Vec3(0.5, 0.5, 0.5))),
                    Catch::Matchers::Contains("8 x 8 x 4 cells, the grid 8 x 8 x 8"));
  FlowParams p;
  p.immersed_viscous_limit = 0.0;
  CHECK_THROWS_WITH(Flow(grid, BoxBoundary{}, rheology::Newtonian({1.0}), p),
                    Catch::Matchers::Contains("immersed_viscous_limit"));
}

TEST_CASE("A slot formed by the mask starts up like the Fourier-series solution under both treatments",
          "[cfd][solid][immersed][poiseuille]") {
  // Start-up of plane Poiseuille flow from rest under G (Batchelor 1967, 4.3): u = G/(2 mu) s (W - s)
  // - sum_{n odd} 4 G W^2 / (mu pi^3 n^3) sin(n pi s / W) exp(-n^2 pi^2 nu t / W^2), s from the lower
  // wall. The slot (32 cells) is formed by the mask in a 48-cell box, as in walls.test.cpp; at
  // t = 0.05 W^2 / nu the transient is 29 % of the steady centre-line speed. The spatial error is
  // the masked discretisation's (h/W)^2 ~ 1e-3 for both; the immersed one-FFT-solve increment
  // (nu dt / h^2 = 0.25, no iteration) may add to it only next to the walls: measured 9.45e-4
  // against 9.24e-4 (exact treatment).
  const double width = 1.0, mu = 1.0, g = 8.0;
  const Index ny = 48, nx = 4;
  const double h = 1.5 * width / ny;
  const double y0 = 8 * h;
  const MacGrid grid({nx, ny, 1}, Vec3(nx * h, 1.5 * width, h));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  const SolidMask mask(grid, complement(slab_distance(Vec3(0, y0 + 0.5 * width, 0), Vec3(0, 1, 0), width)));
  auto exact = [&](double s, double t) {
    double u = g / (2 * mu) * s * (width - s);
    for (int n = 1; n < 400; n += 2)
      u -= 4 * g * width * width / (mu * pi * pi * pi * n * n * n) * std::sin(n * pi * s / width) *
           std::exp(-n * n * pi * pi * mu * t / (width * width));
    return u;
  };
  const double t_end = 0.05, dt = 0.25 * h * h / mu, umax = g / (8 * mu);
  const long steps = std::lround(t_end / dt);
  double errors[2] = {0.0, 0.0};
  for (const SolidTreatment treatment : {SolidTreatment::exact, SolidTreatment::immersed}) {
    const bool immersed = treatment == SolidTreatment::immersed;
    FlowParams p;
    p.density = 1.0;
    p.solid_treatment = treatment;
    IncompressibleFlow flow(grid, bc, rheology::Newtonian({mu}), p, mask);
    flow.set_drive(MeanPressureGradient{Vec3(g, 0, 0)});
    for (long s = 0; s < steps; ++s) flow.step(t_end / static_cast<double>(steps));
    if (immersed) CHECK(flow.last_step().momentum_iterations == 0);  // the one-solve path
    double err = 0.0;
    for (Index j = 0; j < ny; ++j) {
      const double s = grid.cell_centre(0, j, 0)[1] - y0;
      const double e = (s > 0 && s < width) ? exact(s, t_end) : 0.0;
      for (Index i = 0; i < nx; ++i) err = std::max(err, std::abs(flow.velocity(0)(i, j, 0) - e));
    }
    errors[immersed ? 1 : 0] = err / umax;
  }
  INFO("error / u_max: exact " << errors[0] << ", immersed " << errors[1]);
  CHECK(errors[0] <= 1.2e-3);
  CHECK(errors[1] <= 1.2e-3);
  CHECK(std::abs(errors[1] - errors[0]) <= 0.05 * errors[0]);
}

TEST_CASE("A power-law slot with a cylinder gives the same steady flow under both treatments",
          "[cfd][solid][immersed][power-law]") {
  // Shear-dependent viscosity (n = 0.5, local splitting): the immersed treatment keeps the
  // momentum CG and uses the box projection. The transients differ by the immersed slip
  // O(dt^2 dp/dt) on the solid faces (solid_mask.hpp); the steady states of the same masked
  // discretisation agree to the solvers' tolerances. Slot of the walls test (32 of 48 cells) with
  // a cylinder (radius 4 h) across it, so that the projection has work to do; flow-rate
  // controlled. (With the constant splitting the same comparison converges slowly: 8e-3 of u at
  // t = 1, 1.1e-5 at t = 15; not checked here.)
  const double width = 1.0, mean = 1.0, n_idx = 0.5;
  const Index nx = 16, ny = 48;
  const double h = 1.5 * width / ny, y0 = 8 * h;
  const MacGrid grid({nx, ny, 1}, Vec3(nx * h, 1.5 * width, h));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  const Vec3 c(0.5 * nx * h, y0 + 0.5 * width, 0.0);
  const SolidMask mask(
      grid, unite(complement(slab_distance(Vec3(0, y0 + 0.5 * width, 0), Vec3(0, 1, 0), width)),
                  [c, h](const Vec3& x) { return std::hypot(x[0] - c[0], x[1] - c[1]) - 4.0 * h; }));
  auto run = [&](SolidTreatment treatment, int steps) {
    FlowParams p;
    p.density = 1.0;
    p.solid_treatment = treatment;
    p.viscous_splitting = ViscousSplitting::local;
    IncompressibleFlow flow(grid, bc, rheology::PowerLaw({1.0, n_idx, 1e-3}), p, mask);
    flow.set_drive(FlowRateControl{0, mean});
    for (int s = 0; s < steps; ++s) flow.step(0.005);  // Courant ~0.4 past the cylinder
    CHECK(flow.relative_divergence() <= 1e-12);
    return std::make_pair(flow.velocity(0), flow.driving_pressure_gradient()[0]);
  };
  double d = 0.0;
  const auto [u_exact, g_exact] = run(SolidTreatment::exact, 3000);
  const auto [u_imm, g_imm] = run(SolidTreatment::immersed, 3000);
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i) d = std::max(d, std::abs(u_imm(i, j, 0) - u_exact(i, j, 0)));
  INFO("max |u_immersed - u_exact| (steady) " << d << "; G " << g_exact << " / " << g_imm);
  CHECK(d <= 1e-8);
  CHECK_THAT(g_imm, Catch::Matchers::WithinRel(g_exact, 1e-8));
}

TEST_CASE("A forcing written onto a static mask's faces does not leak through the wall (exact treatment)",
          "[cfd][solid][forcing]") {
  // A resolved-coupling forcing spreads onto every face near a particle, solid ones included
  // (a particle touching a masked wall). The exact projection leaves solid faces out, so before
  // step() restored them the forced value stayed and fluid entered through the wall: in example 09's
  // branched slot the measured split drifted from beta 0.200 to 0.250 (docs/studies.md, chapter 6).
  const Index n = 12;
  const MacGrid grid({n, n, n}, Vec3(1.0, 1.0, 1.0));
  FlowParams p;
  p.density = 1.0;
  p.solid_treatment = SolidTreatment::exact;
  Flow flow(grid, BoxBoundary{}, rheology::Newtonian({1.0}), p, sphere_mask(grid, Vec3(0.5, 0.5, 0.5)));
  flow.step(0.01, [](Flow& f, double) {
    auto& u = f.velocity(0);
    for (Index q = 0; q < u.storage_size(); ++q) u[q] = 1.0;
  });
  const SolidMask& m = flow.solid_mask();
  double solid_face_max = 0.0;
  int solid_faces = 0;
  for (Index k = 0; k < n; ++k)
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i)
        if (m.solid(i, j, k) || m.solid((i + n - 1) % n, j, k)) {
          solid_face_max = std::max(solid_face_max, std::abs(flow.velocity(0)(i, j, k)));
          ++solid_faces;
        }
  REQUIRE(solid_faces > 0);
  CHECK(solid_face_max == 0.0);
  CHECK(divergence_everywhere(flow) <= 1e-12);
}
