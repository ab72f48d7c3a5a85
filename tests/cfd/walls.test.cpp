// Solid mask, porous walls, inflow/outflow: slot in a box, Berman (1953), masked projection.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/cfd.hpp"
#include "proppant/core/rng.hpp"
#include "proppant/correlations/slot_flow.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

TEST_CASE("A slot formed by the solid mask inside a larger box reproduces Poiseuille flow within 2 %",
          "[cfd][mask][poiseuille]") {
  // Reference: plane Poiseuille u = G/(2 mu) s (W - s), s the distance from the lower slot wall
  // (eq. 3.1, n = 1). The slot (32 cells) sits in a 48-cell box; the solid cells are outside it.
  // The mirror ghost at solid faces puts the wall half-way, so the discrete error is (h/W)^2 ~ 1e-3
  // as in the box case; 2 % is the target.
  const double width = 1.0, mu = 1.0, rho = 1.0, G = 8.0;
  const Index ny = 48, nx = 4;
  const double h = 1.5 * width / ny;
  const double y0 = 8 * h;  // lower slot wall on a cell face
  const MacGrid grid({nx, ny, 1}, Vec3(nx * h, 1.5 * width, h));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  const SolidMask mask(grid, complement(slab_distance(Vec3(0, y0 + 0.5 * width, 0), Vec3(0, 1, 0), width)));
  FlowParams p;
  p.density = rho;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({mu}), p, mask);
  flow.set_drive(MeanPressureGradient{Vec3(G, 0, 0)});
  const double dt = 4.0 * rho * h * h / mu;
  for (int s = 0; s < 600; ++s) flow.step(dt);
  double err = 0.0, umax = G / (8 * mu) * width * width;
  for (Index j = 0; j < ny; ++j) {
    const double y = grid.cell_centre(0, j, 0)[1];
    const double s = y - y0;
    const double exact = (s > 0 && s < width) ? G / (2 * mu) * s * (width - s) : 0.0;
    for (Index i = 0; i < nx; ++i) err = std::max(err, std::abs(flow.velocity(0)(i, j, 0) - exact));
  }
  INFO("max error / u_max = " << err / umax);
  CHECK(err / umax <= 0.02);
  CHECK(flow.relative_divergence() <= 1e-10);
}

TEST_CASE("Masked projection with the FFT-preconditioned Krylov solver leaves divergence below 1e-10",
          "[cfd][mask][krylov]") {
  // A branched slot (6.2.1): main slot along x plus a branch at 60 degrees, inside a closed box.
  // A random velocity field is projected; the discrete divergence must vanish to 1e-10 relative.
  const MacGrid grid({48, 40, 6}, Vec3(1.2, 1.0, 0.15));
  BoxBoundary bc;
  bc.set(Face::x_low, Outflow{}).set(Face::x_high, Outflow{}).set_axis(1, NoSlipWall{});
  const double deg = pi / 180.0;
  const auto main_slot = slab_distance(Vec3(0, 0.3, 0), Vec3(0, 1, 0), 0.2);
  const auto branch =
      intersect(slab_distance(Vec3(0.6, 0.3, 0), Vec3(std::sin(60 * deg), -std::cos(60 * deg), 0), 0.15),
                half_space_distance(Vec3(0, 0.3, 0), Vec3(0, 1, 0)));
  const SolidMask mask(grid, complement(unite(main_slot, branch)));
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({1e-2}), p, mask);
  Rng rng(3);
  flow.set_velocity(
      [&](const Vec3&) { return Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)); });
  flow.project(1e-2);
  CHECK(flow.relative_divergence() <= 1e-10);
  CHECK(flow.last_step().pressure_iterations > 0);
  // Solid faces stay at rest.
  for (Index j = 0; j < 40; ++j)
    for (Index i = 0; i < 48; ++i)
      if (flow.is_solid_cell(i, j, 2)) CHECK(flow.velocity(0)(i, j, 2) == 0.0);
}

TEST_CASE("Porous-wall channel flow matches Berman's (1953) perturbation solution within 1 %",
          "[cfd][porous][berman][inflow]") {
  // Reference: Berman (1953), J. Appl. Phys. 24:1232, first order in the wall Reynolds number
  // Re_w = a B / nu (a the leak velocity (3.9), B the half width), eta = (y - B)/B:
  //   u / <u>(x) = 3/2 (1 - eta^2) + Re_w (-7 eta^6 + 9 eta^2 - 2) / 280,  <u>(x) = <u>_0 - a x / B,
  //   v = a F(eta), F = (3 eta - eta^3)/2 + Re_w (-eta^7 + 3 eta^3 - 2 eta)/280
  // (re-derived from the similarity ODE F'''' = Re_w (F F''' - F' F''); it equals Berman's
  // u/<u> = 3/2 (1 - eta^2)[1 - Re_w/420 (2 - 7 eta^2 - 7 eta^4)]). At Re_w = 2 the correction is
  // 1.4 % of <u> at the centre; the neglected O(Re_w^2) term and the 32-cell discretisation
  // (~0.1 %) stay well below the 1 % tolerance. Inflow: the same solution at x = 0; outflow p = 0.
  const double width = 1.0, half = 0.5, nu = 0.05, leak = 0.2, u0 = 1.0;
  const double rew = leak * half / nu;  // = 2
  auto F = [&](double e) {
    return 0.5 * (3 * e - e * e * e) + rew * (-std::pow(e, 7) + 3 * e * e * e - 2 * e) / 280.0;
  };
  auto dF = [&](double e) { return 1.5 * (1 - e * e) + rew * (-7 * std::pow(e, 6) + 9 * e * e - 2) / 280.0; };
  const Index nx = 32, ny = 32;
  const MacGrid grid({nx, ny, 1}, Vec3(1.0, width, width / ny));
  BoxBoundary bc;
  bc.set(Face::x_low, Inflow{[&](const Vec3& x, double) {
           const double e = (x[1] - half) / half;
           return Vec3(u0 * dF(e), leak * F(e), 0.0);
         }})
      .set(Face::x_high, Outflow{})
      .set_axis(1, PorousWall{leak});
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({nu}), p);
  flow.advance_to(40.0);  // 2 viscous times W^2/nu
  // Compare at x = 0.5 (face i = 16), away from the outlet's zero-gradient condition.
  const Index i = nx / 2;
  const double xm = grid.face_centre(0, i, 0, 0)[0];
  const double mean = u0 - leak * xm / half;
  double err = 0.0, dev_poiseuille = 0.0;
  for (Index j = 0; j < ny; ++j) {
    const double e = (grid.cell_centre(0, j, 0)[1] - half) / half;
    const double ours = flow.velocity(0)(i, j, 0) / mean;
    err = std::max(err, std::abs(ours - dF(e)) / 1.5);
    dev_poiseuille = std::max(dev_poiseuille, std::abs(ours - 1.5 * (1 - e * e)) / 1.5);
  }
  INFO("max |u/<u> - Berman| / 1.5 = " << err << "; deviation from Poiseuille " << dev_poiseuille);
  CHECK(err <= 0.01);
  // The run resolves the Berman correction itself, not just the parabola.
  CHECK(err < 0.5 * dev_poiseuille);
  CHECK(flow.relative_divergence() <= 1e-10);
}

TEST_CASE("A power-law slot inflow (3.1) stays fully developed through an inflow/outflow slot within 1 %",
          "[cfd][inflow][outflow][power-law]") {
  // Reference: eq. (3.1) with (3.10) (correlations/slot_flow.hpp). The prescribed inflow is the
  // developed profile, so the engine (variable viscosity, explicit transposed stress, outflow
  // p = 0, adaptive dt from the CFL and viscosity-jump limits) must carry it unchanged to the
  // outlet. 1 %: the power-law tolerance (first-order wall shear-rate estimate).
  const double width = 1.0, n_idx = 0.5, mean = 1.0;
  const MacGrid grid({8, 32, 1}, Vec3(0.5, width, width / 32));
  SlotInflow inflow;
  inflow.mean_velocity = mean;
  inflow.slot_width = width;
  inflow.flow_index = n_idx;
  BoxBoundary bc;
  bc.set(Face::x_low, power_law_slot_inflow(inflow)).set(Face::x_high, Outflow{}).set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, bc, rheology::PowerLaw({0.5, n_idx, 1e-3}), p);
  flow.advance_to(1.0);
  const double umax = correlations::slot_max_over_mean_velocity(n_idx) * mean;
  double err = 0.0;
  for (Index j = 0; j < 32; ++j) {
    const double y = grid.cell_centre(0, j, 0)[1];
    err = std::max(err,
                   std::abs(flow.velocity(0)(8, j, 0) - correlations::slot_velocity(y, width, umax, n_idx)));
  }
  INFO("outlet max error / u_max = " << err / umax << " after " << flow.steps() << " steps");
  CHECK(err / umax <= 0.01);
  CHECK(flow.relative_divergence() <= 1e-10);
}

TEST_CASE("Constant-pressure faces (4.8) drive plane Poiseuille flow with the imposed pressure drop",
          "[cfd][constant-pressure][poiseuille]") {
  // Reference: u = G/(2 mu) y (W - y) with G = (p_in - p_out) / L, and the linear pressure
  // p(x) = p_in (1 - x/L). Discrete steady error (h/W)^2 = 9.77e-4 as for the periodic slot;
  // tolerance 1e-3 (issue 4's Poiseuille target). The pressure is exact for a linear profile.
  const double width = 1.0, length = 2.0, mu = 1.0, p_in = 16.0;
  const MacGrid grid({16, 32, 1}, Vec3(length, width, width / 32));
  BoxBoundary bc;
  bc.set(Face::x_low, ConstantPressure{p_in})
      .set(Face::x_high, ConstantPressure{0.0})
      .set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({mu}), p);
  const double h = width / 32;
  for (int s = 0; s < 600; ++s) flow.step(4 * h * h / mu);
  const double G = p_in / length, umax = G * width * width / (8 * mu);
  double err = 0.0, perr = 0.0;
  for (Index i = 0; i <= 16; ++i)
    for (Index j = 0; j < 32; ++j) {
      const double y = grid.cell_centre(0, j, 0)[1];
      err = std::max(err, std::abs(flow.velocity(0)(i, j, 0) - G / (2 * mu) * y * (width - y)));
      if (i < 16)
        perr = std::max(
            perr, std::abs(flow.pressure()(i, j, 0) - p_in * (1 - grid.cell_centre(i, j, 0)[0] / length)));
    }
  INFO("velocity error / u_max = " << err / umax << ", pressure error = " << perr);
  CHECK(err / umax <= 1e-3);
  CHECK(perr <= 1e-9 * p_in);
  CHECK(flow.relative_divergence() <= 1e-10);
}

TEST_CASE(
    "A power-law slot formed by the solid mask reproduces u_max/<u> (3.10) and profile (3.1) within 1 %",
    "[cfd][mask][power-law]") {
  // Reference: eq. (3.1), (3.10). As the masked Newtonian slot, with the variable-viscosity path:
  // the strain rate on edges at the solid wall uses the same mirror as the viscous flux.
  const double width = 1.0, mean = 1.0, n_idx = 0.5;
  const Index ny = 48;
  const double h = 1.5 * width / ny, y0 = 8 * h;
  const MacGrid grid({1, ny, 1}, Vec3(width, 1.5 * width, width));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  const SolidMask mask(grid, complement(slab_distance(Vec3(0, y0 + 0.5 * width, 0), Vec3(0, 1, 0), width)));
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow flow(grid, bc, rheology::PowerLaw({1.0, n_idx, 1e-3}), p, mask);
  flow.set_drive(FlowRateControl{0, mean});  // the controller averages over fluid faces only
  for (int s = 0; s < 1500; ++s) flow.step(0.02);
  double umax = 0.0, sum = 0.0;
  for (Index j = 0; j < ny; ++j) {
    umax = std::max(umax, flow.velocity(0)(0, j, 0));
    sum += flow.velocity(0)(0, j, 0);
  }
  const double slot_mean = sum / 32.0;  // 32 fluid rows
  CHECK_THAT(slot_mean, Catch::Matchers::WithinRel(mean, 1e-10));
  const double ratio = correlations::slot_max_over_mean_velocity(n_idx);
  double err = 0.0;
  for (Index j = 0; j < ny; ++j) {
    const double s = grid.cell_centre(0, j, 0)[1] - y0;
    const double exact =
        (s > 0 && s < width) ? correlations::slot_velocity(s, width, ratio * slot_mean, n_idx) : 0.0;
    err = std::max(err, std::abs(flow.velocity(0)(0, j, 0) - exact));
  }
  INFO("u_max/<u> = " << umax / slot_mean << ", profile error / u_max = " << err / (ratio * slot_mean));
  CHECK_THAT(umax / slot_mean, Catch::Matchers::WithinRel(ratio, 0.01));
  CHECK(err / (ratio * slot_mean) <= 0.01);
}

TEST_CASE("The turbulent inflow follows the defect law (6.2) and carries the requested mean flow",
          "[cfd][inflow][turbulent]") {
  // Reference: (6.2) with u_max, u_tau from (6.3) and <u> = u_max - u_tau/kappa (the exact mean
  // of the log profile); the clipped near-wall layer (y < B exp(-kappa u_max/u_tau)) carries
  // O(B exp(-kappa x)) of the flow, far below the 0.5 % tolerance at Re_tau ~ 1e3.
  SlotInflow s;
  s.mean_velocity = 1.0;
  s.slot_width = 0.02;
  const double nu = 1e-6;  // water; Re = <u> B / nu = 1e4
  const Inflow in = turbulent_slot_inflow(s, nu);
  const auto prof = correlations::turbulent_slot_profile(1.0, 0.02, nu);
  const int m = 200000;
  double sum = 0.0;
  for (int i = 0; i < m; ++i) sum += in.velocity(Vec3(0, (i + 0.5) * s.slot_width / m, 0), 0.0).x();
  CHECK_THAT(sum / m, Catch::Matchers::WithinRel(1.0, 5e-3));
  const double yq = 0.25 * s.slot_width;
  const double expected = prof.friction_velocity / 0.41 * std::log(0.5) + prof.max_velocity;
  CHECK_THAT(in.velocity(Vec3(0, yq, 0), 0.0).x(), Catch::Matchers::WithinRel(expected, 1e-12));
  CHECK(in.velocity(Vec3(0, -1e-3, 0), 0.0).x() == 0.0);
  // At a branch outlet the profile is re-solved for (1 - beta)<u>, not scaled: the shape changes.
  s.branch_fraction = 0.5;
  const Inflow out = turbulent_slot_inflow(s, nu);
  const double ratio_centre =
      out.velocity(Vec3(0, 0.01, 0), 0.0).x() / in.velocity(Vec3(0, 0.01, 0), 0.0).x();
  CHECK(ratio_centre > 0.5);  // lower Re: flatter defect, relatively larger centre-line speed
  CHECK_THROWS_WITH(turbulent_slot_inflow(s, -1.0),
                    "turbulent_slot_inflow: kinematic_viscosity = -1 is outside (0, inf)");
  s.flow_index = 0.5;
  CHECK_THROWS_AS(turbulent_slot_inflow(s, nu), InvalidParameter);
}

TEST_CASE("A 3D porous-wall channel (z periodic) keeps w = 0 to round-off and equals the 2D Berman run",
          "[cfd][porous][berman][3d]") {
  // Issue 9, defect 1: the boundary scratch of the direct Crank-Nicolson solves was shared by the
  // three components and never cleared, so v's leak on the low wall was read as boundary data of
  // w: max|w| = 0.145 on this 16 x 16 x 4 channel where w must vanish. Reference: the same
  // channel in 2D (w dormant there), which the Berman test above checks against the analytical
  // solution; the 3D run has no z variation, so it must equal the 2D run to round-off.
  const double width = 1.0, half = 0.5, nu = 0.05, leak = 0.2, u0 = 1.0;
  const double rew = leak * half / nu;
  auto F = [&](double e) {
    return 0.5 * (3 * e - e * e * e) + rew * (-std::pow(e, 7) + 3 * e * e * e - 2 * e) / 280.0;
  };
  auto dF = [&](double e) { return 1.5 * (1 - e * e) + rew * (-7 * std::pow(e, 6) + 9 * e * e - 2) / 280.0; };
  auto make = [&](Index nz) {
    const MacGrid grid({16, 16, nz}, Vec3(1.0, width, 0.25));
    BoxBoundary bc;
    bc.set(Face::x_low, Inflow{[&](const Vec3& x, double) {
             const double e = (x[1] - half) / half;
             return Vec3(u0 * dF(e), leak * F(e), 0.0);
           }})
        .set(Face::x_high, Outflow{})
        .set_axis(1, PorousWall{leak});
    FlowParams p;
    p.density = 1.0;
    p.max_time_step = 0.02;  // the same step sequence in 2D and 3D
    return IncompressibleFlow(grid, bc, rheology::Newtonian({nu}), p);
  };
  auto flow2 = make(1), flow3 = make(4);
  for (int s = 0; s < 300; ++s) {
    flow2.step(0.02);
    flow3.step(0.02);
  }
  double wmax = 0.0, du = 0.0, umax = 0.0;
  for (Index k = 0; k < 4; ++k)
    for (Index j = 0; j < 16; ++j)
      for (Index i = 0; i < 16; ++i) {
        wmax = std::max(wmax, std::abs(flow3.velocity(2)(i, j, k)));
        du = std::max(du, std::abs(flow3.velocity(0)(i, j, k) - flow2.velocity(0)(i, j, 0)));
        umax = std::max(umax, std::abs(flow2.velocity(0)(i, j, 0)));
      }
  INFO("max|w| = " << wmax << ", max|u_3D - u_2D| / max|u| = " << du / umax);
  CHECK(wmax <= 1e-12);
  CHECK(du / umax <= 1e-12);
  CHECK(flow3.relative_divergence() <= 1e-10);
}
