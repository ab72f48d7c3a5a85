// Verification of the k-epsilon turbulence policy (cfd/turbulence/): wall function against the
// log law, the source terms against the exact decay of homogeneous turbulence, positivity,
// and fully developed channel flow against the DNS of Moser, Kim & Mansour (1999), the log law
// and Dean's (1978) correlation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "proppant/cfd.hpp"
#include "proppant/cfd/turbulence/channel.hpp"
#include "proppant/cfd/turbulence/k_epsilon.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

static_assert(TurbulenceModel<KEpsilon>);
static_assert(TransportedTurbulence<KEpsilon>);
static_assert(!LocalTurbulence<KEpsilon>);
static_assert(TurbulenceModel<NoTurbulence> && !TransportedTurbulence<NoTurbulence>);
static_assert(!TurbulenceModel<rheology::Newtonian>);

namespace {

// The DNS mean profile u+(y+) of MKM (1999), tests/cfd/data/mkm1999/ (README there).
struct DnsProfile {
  std::vector<double> y_plus, u_plus;
  double at(double yp) const {
    REQUIRE(yp >= y_plus.front());
    REQUIRE(yp <= y_plus.back());
    const auto it = std::upper_bound(y_plus.begin(), y_plus.end(), yp);
    const std::size_t i =
        static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - y_plus.begin(), y_plus.size() - 1));
    const double t = (yp - y_plus[i - 1]) / (y_plus[i] - y_plus[i - 1]);
    return u_plus[i - 1] + t * (u_plus[i] - u_plus[i - 1]);
  }
  // Bulk velocity U_b+ = int_0^1 U+ d(y/h) (trapezoid over the 129 points).
  double bulk(double re_tau) const {
    double s = 0.0;
    for (std::size_t i = 1; i < y_plus.size(); ++i)
      s += 0.5 * (u_plus[i] + u_plus[i - 1]) * (y_plus[i] - y_plus[i - 1]) / re_tau;
    return s;
  }
};

DnsProfile read_dns(const std::string& file) {
  const auto t = io::read_csv(std::string(PROPPANT_SOURCE_DIR) + "/tests/cfd/data/mkm1999/" + file);
  DnsProfile d;
  d.y_plus = t.column("y_plus");
  d.u_plus = t.column("u_plus");
  REQUIRE(d.y_plus.size() == 129);
  return d;
}

}  // namespace

TEST_CASE("Log-law wall function: y*_lam solves y = ln(E y)/kappa and tau_w reproduces the log law",
          "[cfd][turbulence]") {
  const LogLawWallFunction wf(0.09, 0.41, 5.2, WallFunctionKind::standard);
  const double yl = wf.laminar_limit();
  CHECK_THAT(yl, WithinAbs(std::log(std::exp(0.41 * 5.2) * yl) / 0.41, 1e-12));
  CHECK_THAT(yl, WithinAbs(11.06, 0.01));
  // A cell at y+ in the log layer of a flow with u_tau = 0.03 m/s, nu = 1e-6: k in equilibrium
  // (k = u_tau^2 / sqrt(C_mu)) and U_P on the log law must give tau_w = rho u_tau^2.
  const double ut = 0.03, nu = 1e-6;
  for (double yp : {30.0, 100.0, 300.0}) {
    const double y = yp * nu / ut;
    const double up = ut * (std::log(yp) / 0.41 + 5.2);
    const auto v = wf.evaluate(ut * ut / std::sqrt(0.09), y, nu, up);
    CHECK_THAT(v.y_star, WithinRel(yp, 1e-12));
    CHECK_THAT(v.shear_stress, WithinRel(ut * ut, 1e-12));
    // Equilibrium: production = dissipation = u_tau^3 / (kappa y).
    CHECK_THAT(v.production, WithinRel(ut * ut * ut / (0.41 * y), 1e-12));
    CHECK_THAT(v.dissipation, WithinRel(ut * ut * ut / (0.41 * y), 1e-12));
  }
  // In the sublayer the standard form is laminar; the scalable one (Grotjans & Menter 1998)
  // evaluates the log law at y*_lam: tau_w / rho = kappa u_k U / ln(E y*_lam) = u_k U / y*_lam.
  const auto lam = wf.evaluate(1e-6, 1e-4, 1e-6, 0.1);
  CHECK(lam.y_star < yl);
  CHECK(lam.wall_viscosity == 0.0);
  CHECK_THAT(lam.shear_stress, WithinRel(1e-6 * 0.1 / 1e-4, 1e-12));
  const LogLawWallFunction sc(0.09, 0.41, 5.2, WallFunctionKind::scalable);
  const auto s = sc.evaluate(1e-6, 1e-4, 1e-6, 0.1);
  const double uk = std::pow(0.09, 0.25) * 1e-3;
  CHECK_THAT(s.shear_stress, WithinRel(uk * 0.1 / yl, 1e-12));
  CHECK(s.shear_stress < lam.shear_stress);
  CHECK(1e-6 + s.wall_viscosity > 0.0);
  // Above y*_lam both variants are the same function.
  for (double yp : {30.0, 100.0}) {
    const double y = yp * nu / ut, up = ut * (std::log(yp) / 0.41 + 5.2), k = ut * ut / std::sqrt(0.09);
    CHECK_THAT(sc.evaluate(k, y, nu, up).shear_stress,
               WithinRel(wf.evaluate(k, y, nu, up).shear_stress, 1e-14));
  }
}

TEST_CASE("k-epsilon: homogeneous decay matches the exact solution at first order in dt",
          "[cfd][turbulence]") {
  // No mean flow: dk/dt = -eps, deps/dt = -C2 eps^2 / k, exactly
  // k(t) = k0 (1 + (C2 - 1) eps0 t / k0)^(-1/(C2 - 1)) (Pope 2000, section 10.4: the decay of homogeneous
  // turbulence).
  const double k0 = 1e-2, e0 = 1e-2, c2 = 1.92, t_end = 2.0;
  auto exact = [&](double t) { return k0 * std::pow(1.0 + (c2 - 1.0) * e0 * t / k0, -1.0 / (c2 - 1.0)); };
  std::vector<double> err;
  for (int n : {20, 40, 80}) {
    const MacGrid grid({2, 2, 2}, Vec3(1.0, 1.0, 1.0));
    KEpsilon::Params kp;
    kp.initial_k = k0;
    kp.initial_dissipation = e0;
    IncompressibleFlow<rheology::Newtonian, KEpsilon> flow(grid, BoxBoundary{}, rheology::Newtonian({1e-3}),
                                                           {}, SolidMask{}, KEpsilon(kp));
    for (int s = 0; s < n; ++s) flow.step(t_end / n);
    const double k = flow.turbulence().kinetic_energy(1, 1, 1);
    err.push_back(std::abs(k - exact(t_end)) / exact(t_end));
  }
  const double order = std::log2(err[1] / err[2]);
  INFO("relative errors " << err[0] << " " << err[1] << " " << err[2] << ", order " << order);
  // First order in dt (backward-Euler sinks): 0.68 % at 80 steps over 2 turbulence time scales k0/eps0.
  CHECK(err[2] < 1e-2);
  CHECK_THAT(order, WithinAbs(1.0, 0.1));
}

namespace {

// Compare a channel result with the DNS profile and the log law; returns the largest relative
// u+ error against the DNS over all cell centres (all lie outside the viscous sublayer here).
double max_dns_error(const TurbulentChannelResult& r, const DnsProfile& dns) {
  double worst = 0.0;
  for (std::size_t i = 0; i < r.y_plus.size(); ++i) {
    const double ref = dns.at(std::min(r.y_plus[i], dns.y_plus.back()));
    const double e = std::abs(r.u_plus[i] - ref) / ref;
    std::printf("  y+ %8.2f  u+ %8.4f  DNS %8.4f  log law %8.4f  (%+.2f %%)\n", r.y_plus[i], r.u_plus[i], ref,
                log_law_velocity(r.y_plus[i]), 100.0 * (r.u_plus[i] - ref) / ref);
    worst = std::max(worst, e);
  }
  return worst;
}

}  // namespace

TEST_CASE("k-epsilon channel at Re_tau 590 (3D, periodic x and z): u_tau and u+(y+) within 3 % of the DNS",
          "[cfd][turbulence][channel]") {
  // Reference: Moser, Kim & Mansour (1999), chan590.means (Re_tau = 587.19). Driven at the DNS
  // bulk velocity U_b+ (trapezoid over the DNS profile), so the DNS friction velocity is 1.
  const DnsProfile dns = read_dns("chan590_means.csv");
  TurbulentChannelCase c;
  c.friction_reynolds = 587.19;
  c.bulk_velocity = dns.bulk(587.19);
  CHECK_THAT(c.bulk_velocity, WithinAbs(18.654, 1e-3));
  c.cells_across = 20;  // first cell centre at y+ = 29
  c.cells_along = 4;
  const auto r = run_turbulent_channel(c);
  REQUIRE(r.steady);
  const double dean = dean_friction_velocity(c.bulk_velocity, 1.0, 1.0 / c.friction_reynolds);
  std::printf(
      "Re_tau 590, 4 x 20 x 4: u_tau = %.5f (DNS 1, Dean %.5f), wall-function u_tau %.5f, y1+ %.2f, %ld "
      "steps\n",
      r.friction_velocity, dean, r.wall_friction_velocity, r.first_cell_y_plus, r.steps);
  // 3 %: the model-form error expected of standard k-epsilon with log-law wall functions
  // (docs/cfd.md, "Tolerances"); the issue asks 5 %. Dean: 5 %, the DNS itself is 2.1 % from it.
  CHECK_THAT(r.friction_velocity, WithinRel(1.0, 0.03));
  CHECK_THAT(r.friction_velocity, WithinRel(dean, 0.05));
  // The steady momentum balance: the wall function's shear equals the drive.
  CHECK_THAT(r.wall_friction_velocity, WithinRel(r.friction_velocity, 1e-6));
  CHECK(max_dns_error(r, dns) < 0.03);
  // The log law (kappa 0.41, B 5.2) in the log layer, 30 <= y+ <= 0.3 Re_tau.
  for (std::size_t i = 0; i < r.y_plus.size(); ++i)
    if (r.y_plus[i] >= 29.0 && r.y_plus[i] <= 0.3 * 587.19)
      CHECK_THAT(r.u_plus[i], WithinRel(log_law_velocity(r.y_plus[i]), 0.03));
}

TEST_CASE("k-epsilon channel at Re_tau 395: u_tau and u+(y+) within 3 % of the DNS",
          "[cfd][turbulence][channel]") {
  // Reference: MKM (1999) chan395.means (Re_tau = 392.24).
  const DnsProfile dns = read_dns("chan395_means.csv");
  TurbulentChannelCase c;
  c.friction_reynolds = 392.24;
  c.bulk_velocity = dns.bulk(392.24);
  CHECK_THAT(c.bulk_velocity, WithinAbs(17.545, 1e-3));
  c.cells_across = 12;  // y1+ = 33
  const auto r = run_turbulent_channel(c);
  REQUIRE(r.steady);
  const double dean = dean_friction_velocity(c.bulk_velocity, 1.0, 1.0 / c.friction_reynolds);
  std::printf("Re_tau 395, 3 x 12 x 3: u_tau = %.5f (DNS 1, Dean %.5f), y1+ %.2f\n", r.friction_velocity,
              dean, r.first_cell_y_plus);
  CHECK_THAT(r.friction_velocity, WithinRel(1.0, 0.03));
  CHECK_THAT(r.friction_velocity, WithinRel(dean, 0.05));
  CHECK(max_dns_error(r, dns) < 0.03);
}

TEST_CASE("k-epsilon channel: u_tau under grid refinement with the first cell in the log layer",
          "[cfd][turbulence][channel]") {
  // y1+ = 58, 42, 29: the standard wall function's range. u_tau must stay within 3 % of the DNS
  // and move by less than 0.5 % between the grids. There is no formal order to measure: with a
  // wall function the first cell's y+ changes with the grid and its effect dominates (finer
  // grids with y1+ < 30: the scalable test below and docs/cfd.md).
  TurbulentChannelCase c;
  c.friction_reynolds = 587.19;
  c.bulk_velocity = read_dns("chan590_means.csv").bulk(587.19);
  c.cells_along = 1;
  std::vector<double> ut;
  for (Index n : {10, 14, 20}) {
    c.cells_across = n;
    const auto r = run_turbulent_channel(c);
    REQUIRE(r.steady);
    std::printf("Re_tau 590, %ld cells across (y1+ %.1f): u_tau = %.5f\n", static_cast<long>(n),
                r.first_cell_y_plus, r.friction_velocity);
    CHECK_THAT(r.friction_velocity, WithinRel(1.0, 0.03));
    ut.push_back(r.friction_velocity);
  }
  const auto [lo, hi] = std::minmax_element(ut.begin(), ut.end());
  CHECK((*hi - *lo) / *lo < 5e-3);
}

TEST_CASE("k-epsilon channel, scalable wall function: u_tau grid-independent down to y1+ 5",
          "[cfd][turbulence][channel]") {
  // Grotjans & Menter (1998): the first cell below y*_lam is treated as if at y*_lam, so u_tau
  // and the outer profile (y+ >= 30) stay on the coarse-grid solution as the grid is refined to
  // y1+ = 29, 9.6, 4.8 (the standard function switches to the laminar shear there and moves
  // u_tau by +3.6 % at y1+ 10: docs/cfd.md). Cells below y+ 30 are not checked: a wall
  // function does not resolve the buffer layer.
  const DnsProfile dns = read_dns("chan590_means.csv");
  TurbulentChannelCase c;
  c.friction_reynolds = 587.19;
  c.bulk_velocity = dns.bulk(587.19);
  c.cells_along = 1;
  c.closure.wall_function = WallFunctionKind::scalable;
  std::vector<double> ut;
  for (Index n : {20, 60, 120}) {
    c.cells_across = n;
    const auto r = run_turbulent_channel(c);
    REQUIRE(r.steady);
    double worst = 0.0;
    for (std::size_t i = 0; i < r.y_plus.size(); ++i)
      if (r.y_plus[i] >= 30.0)
        worst = std::max(worst, std::abs(r.u_plus[i] - dns.at(r.y_plus[i])) / dns.at(r.y_plus[i]));
    std::printf(
        "Re_tau 590 scalable, %ld cells across (y1+ %.1f): u_tau = %.5f, max u+ error (y+ >= 30) %.2f %%\n",
        static_cast<long>(n), r.first_cell_y_plus, r.friction_velocity, 100.0 * worst);
    CHECK_THAT(r.friction_velocity, WithinRel(1.0, 0.03));
    CHECK(worst < 0.05);
    ut.push_back(r.friction_velocity);
  }
  const auto [lo, hi] = std::minmax_element(ut.begin(), ut.end());
  CHECK((*hi - *lo) / *lo < 0.015);
}

TEST_CASE("k-epsilon channel: walls as solid cells give the box-wall solution",
          "[cfd][turbulence][channel]") {
  // The wall function at a masked (staircase, face-aligned) wall: the same wall distance, the
  // same mirror, the same edges: the same u_tau to the solver tolerances.
  TurbulentChannelCase c;
  c.cells_across = 14;
  c.cells_along = 2;
  c.end_time = 40.0;
  c.steady_tolerance = 0.0;  // the same number of steps for both
  const auto box = run_turbulent_channel(c);
  c.walls = ChannelWalls::mask;
  const auto masked = run_turbulent_channel(c);
  CHECK_THAT(masked.friction_velocity, WithinRel(box.friction_velocity, 1e-6));
  REQUIRE(masked.u_plus.size() == box.u_plus.size());
  for (std::size_t i = 0; i < box.u_plus.size(); ++i)
    CHECK_THAT(masked.u_plus[i], WithinRel(box.u_plus[i], 1e-6));
}

TEST_CASE("k-epsilon: the implicit sinks keep k and epsilon positive for any time step",
          "[cfd][turbulence]") {
  // One step 1000 turbulence time scales long: explicit Euler would give k = k0 (1 - 1000) < 0.
  const MacGrid grid({2, 2, 2}, Vec3(1.0, 1.0, 1.0));
  KEpsilon::Params kp;
  kp.initial_k = 1e-2;
  kp.initial_dissipation = 1e-2;
  IncompressibleFlow<rheology::Newtonian, KEpsilon> flow(grid, BoxBoundary{}, rheology::Newtonian({1e-3}), {},
                                                         SolidMask{}, KEpsilon(kp));
  flow.step(1000.0);
  const double k = flow.turbulence().kinetic_energy(0, 0, 0), e = flow.turbulence().dissipation(0, 0, 0);
  CHECK(k > 0.0);
  CHECK(e > 0.0);
  CHECK(k < 1e-2);
}

TEST_CASE("k-epsilon: uniform inflow (3.11) decays downstream as homogeneous turbulence, first order in h",
          "[cfd][turbulence]") {
  // Inflow x_low at u = b with k_in, eps_in; Outflow x_high; periodic y and z. No shear, and a
  // Peclet number b L / nu_t of 1e5: the steady k(x) is the homogeneous decay at t = x / b,
  // k = k_in (1 + (C2 - 1) eps_in x / (b k_in))^(-1/(C2 - 1)). The upwind transport is first order.
  const double b = 1.0, k_in = 1e-4, e_in = 1e-4, c2 = 1.92, len = 1.0;
  auto exact = [&](double x) {
    return k_in * std::pow(1.0 + (c2 - 1.0) * e_in * x / (b * k_in), -1.0 / (c2 - 1.0));
  };
  std::vector<double> err;
  for (Index n : {32, 64, 128}) {
    const MacGrid grid({n, 1, 1}, Vec3(len, 0.1, 0.1));
    BoxBoundary bc;
    bc.set(Face::x_low, uniform_inflow(b)).set(Face::x_high, Outflow{});
    KEpsilon::Params kp;
    kp.initial_k = k_in;
    kp.initial_dissipation = e_in;
    kp.inflow = [&](const Vec3&) { return KEpsilonValue{k_in, e_in}; };
    IncompressibleFlow<rheology::Newtonian, KEpsilon> flow(grid, bc, rheology::Newtonian({1e-3}), {},
                                                           SolidMask{}, KEpsilon(kp));
    flow.set_velocity([&](const Vec3&) { return Vec3(b, 0.0, 0.0); });
    flow.advance_to(3.0 * len / b);
    double e = 0.0;
    for (Index i = 0; i < n; ++i) {
      const double x = grid.cell_centre(i, 0, 0)[0];
      e = std::max(e, std::abs(flow.turbulence().kinetic_energy(i, 0, 0) - exact(x)) / exact(x));
    }
    err.push_back(e);
  }
  const double order = std::log2(err[1] / err[2]);
  INFO("max relative errors " << err[0] << " " << err[1] << " " << err[2] << ", order " << order);
  CHECK(err[2] < 0.02);
  CHECK_THAT(order, WithinAbs(1.0, 0.15));
}

TEST_CASE(
    "k-epsilon slot with an Inflow face and an Outflow or VelocityOutlet face keeps the fully developed "
    "channel solution",
    "[cfd][turbulence][channel][outlet]") {
  // The branched slot's set-up (walls in y, Inflow x_low, Outflow x_high, one periodic cell in z)
  // fed with the periodic channel's steady u, k and eps (Re_tau 395, 12 cells across, y1+ 32):
  // an x-invariant state is a steady solution of the open problem too, so after two
  // flow-throughs the outlet column must carry the inflow profile and the pressure must fall
  // at the periodic run's driving gradient. Tolerances: the reference's own steadiness (u_tau
  // changes by < 1e-6 per h/u_tau) and the momentum solver's 1e-10. The same with the branched
  // slot's outlet 1, a VelocityOutlet carrying the inflow profile (k and eps of zero gradient
  // there, the edges on it at the mean eddy viscosity of their cells).
  const bool velocity_outlet = GENERATE(false, true);
  TurbulentChannelCase c;
  c.friction_reynolds = 392.24;
  c.bulk_velocity = read_dns("chan395_means.csv").bulk(392.24);
  c.cells_across = 12;
  c.cells_along = 1;
  const auto ref = run_turbulent_channel(c);
  REQUIRE(ref.steady);
  const double nu = 1.0 / c.friction_reynolds, ut = ref.friction_velocity, hy = 2.0 / 12.0;
  const Index half = 6;
  auto cell_of = [&](double y) {
    const Index j = std::clamp<Index>(static_cast<Index>(std::floor(y / hy)), 0, 11);
    return static_cast<std::size_t>(j < half ? j : 11 - j);
  };
  auto u_at = [&](double y) { return ref.u_plus[cell_of(y)] * ut; };
  auto ke_at = [&](double y) {
    const std::size_t j = cell_of(y);
    return KEpsilonValue{ref.k_plus[j] * ut * ut, ref.epsilon_plus[j] * ut * ut * ut * ut / nu};
  };
  const Index nx = 24;
  const double length = 12.0;
  const MacGrid grid({nx, 12, 1}, Vec3(length, 2.0, 0.5));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  const auto profile = [&](const Vec3& x, double) { return Vec3(u_at(x[1]), 0.0, 0.0); };
  bc.set(Face::x_low, Inflow{profile});
  if (velocity_outlet)
    bc.set(Face::x_high, VelocityOutlet{profile});
  else
    bc.set(Face::x_high, Outflow{});
  KEpsilon::Params kp;
  kp.inflow = [&](const Vec3& x) { return ke_at(x[1]); };
  FlowParams fp;
  fp.density = 1.0;
  fp.max_time_step = 0.05;
  fp.momentum_tolerance = 1e-10;
  IncompressibleFlow<rheology::Newtonian, KEpsilon> flow(grid, bc, rheology::Newtonian({nu}), fp, SolidMask{},
                                                         KEpsilon(kp));
  flow.set_velocity([&](const Vec3& x) { return Vec3(u_at(x[1]), 0.0, 0.0); });
  flow.turbulence().set_state([&](const Vec3& x) { return ke_at(x[1]); });
  flow.advance_to(2.0 * length / c.bulk_velocity);
  double du = 0.0, dk = 0.0;
  for (Index j = 0; j < 12; ++j) {
    const double y = grid.cell_centre(0, j, 0)[1];
    du = std::max(du, std::abs(flow.cell_velocity(nx - 1, j, 0)[0] - u_at(y)) / u_at(y));
    dk = std::max(dk, std::abs(flow.turbulence().kinetic_energy(nx - 1, j, 0) - ke_at(y).k) / ke_at(y).k);
  }
  // -dp/dx between two interior columns, averaged over the height.
  double dp = 0.0;
  const Index i0 = 4, i1 = nx - 5;
  for (Index j = 0; j < 12; ++j) dp += (flow.pressure()(i0, j, 0) - flow.pressure()(i1, j, 0)) / 12.0;
  const double g = dp / (grid.cell_centre(i1, 0, 0)[0] - grid.cell_centre(i0, 0, 0)[0]);
  std::printf(
      "open slot (%s), Re_tau 395: outlet u max rel. change %.2e, k %.2e; -dp/dx %.6f vs periodic %.6f\n",
      velocity_outlet ? "VelocityOutlet" : "Outflow", du, dk, g, ut * ut);
  CHECK(du < 1e-4);
  CHECK(dk < 1e-4);
  CHECK_THAT(g, WithinRel(ut * ut, 1e-4));
}

TEST_CASE("k-epsilon with a power-law fluid of n = 1 reproduces the Newtonian channel",
          "[cfd][turbulence][channel]") {
  // The closure reads the fluid policy's viscosity at the local shear rate; n = 1 must give
  // the Newtonian run (same steps) to the solver tolerances.
  TurbulentChannelCase c;
  c.friction_reynolds = 392.24;
  c.bulk_velocity = 17.545;
  c.cells_across = 12;
  c.cells_along = 1;
  c.end_time = 30.0;
  c.steady_tolerance = 0.0;
  const auto newtonian = run_turbulent_channel(c);
  rheology::PowerLaw::Params pp;
  pp.consistency = 1.0 / c.friction_reynolds;
  pp.flow_index = 1.0;
  const auto power = run_turbulent_channel<rheology::PowerLaw>(c, rheology::PowerLaw(pp));
  CHECK_THAT(power.friction_velocity, WithinRel(newtonian.friction_velocity, 1e-9));
  for (std::size_t i = 0; i < newtonian.u_plus.size(); ++i)
    CHECK_THAT(power.u_plus[i], WithinRel(newtonian.u_plus[i], 1e-9));
}
