// Verification of the low-Re Launder-Sharma k-epsilon closure (cfd/turbulence/launder_sharma.hpp),
// integrated to the wall: fully developed channel flow against the DNS of Moser, Kim & Mansour
// (1999) at Re_tau 180 and 395 with the first cell at y+ ~ 1, against OpenFOAM v1912's
// LaunderSharmaKE on the same grids (bench/peers/openfoam/channel_kepsilon.py), the exact decay
// of homogeneous turbulence, and walls as solid cells. docs/turbulence.md has the full comparison.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "proppant/cfd.hpp"
#include "proppant/cfd/turbulence/channel.hpp"
#include "proppant/cfd/turbulence/launder_sharma.hpp"
#include "proppant/cfd/validation/channel_dns.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

static_assert(TurbulenceModel<LaunderSharmaKEpsilon>);
static_assert(TransportedTurbulence<LaunderSharmaKEpsilon>);
static_assert(!LocalTurbulence<LaunderSharmaKEpsilon>);

namespace {

// u+(y+) of MKM (1999), tests/cfd/data/mkm1999/ (README there), linear between the points.
using Dns = validation::ChannelDnsProfile;

// chan180.means holds 65 points from the wall to the centre, chan395.means 129.
Dns read_dns(const std::string& file, std::size_t rows) {
  const Dns d = Dns::read(std::string(PROPPANT_SOURCE_DIR) + "/tests/cfd/data/mkm1999/" + file);
  REQUIRE(d.y_plus.size() == rows);
  return d;
}

// Largest relative u+ error against the DNS for y+ >= 5 (outside the viscous sublayer).
double max_error_outside_sublayer(const TurbulentChannelResult& r, const Dns& dns, double* where = nullptr) {
  double worst = 0.0;
  for (std::size_t i = 0; i < r.y_plus.size(); ++i) {
    if (r.y_plus[i] < 5.0) continue;
    const double ref = dns.at(std::min(r.y_plus[i], dns.y_plus.back()));
    const double e = std::abs(r.u_plus[i] - ref) / ref;
    if (e > worst) {
      worst = e;
      if (where) *where = r.y_plus[i];
    }
  }
  return worst;
}

TurbulentChannelCase low_re_case(double re_tau, double bulk, Index cells) {
  TurbulentChannelCase c;
  c.friction_reynolds = re_tau;
  c.bulk_velocity = bulk;
  c.cells_across = cells;
  c.cells_along = 1;  // 1D in y: the RANS channel is uniform in x and z
  return c;
}

}  // namespace

TEST_CASE("Launder-Sharma damping functions: the published forms at Rt = 0, 50 and large Rt",
          "[cfd][turbulence][low-re]") {
  // f_mu = exp(-3.4 / (1 + Rt/50)^2), f2 = 1 - 0.3 exp(-Rt^2) (Launder & Sharma 1974; Patel,
  // Rodi & Scheuerer 1985, table 1).
  CHECK_THAT(LaunderSharmaKEpsilon::f_mu(0.0), WithinRel(std::exp(-3.4), 1e-14));
  CHECK_THAT(LaunderSharmaKEpsilon::f_mu(50.0), WithinRel(std::exp(-0.85), 1e-14));
  CHECK_THAT(LaunderSharmaKEpsilon::f_mu(1e8), WithinAbs(1.0, 1e-10));
  CHECK_THAT(LaunderSharmaKEpsilon::f_2(0.0), WithinRel(0.7, 1e-14));
  CHECK_THAT(LaunderSharmaKEpsilon::f_2(1.0), WithinRel(1.0 - 0.3 * std::exp(-1.0), 1e-14));
  CHECK(LaunderSharmaKEpsilon::f_2(100.0) == 1.0);
  LaunderSharmaKEpsilon::Params p;
  p.c2 = -1.0;
  CHECK_THROWS_AS(LaunderSharmaKEpsilon(p), InvalidParameter);
  p = {};
  p.inflow_intensity = 1.5;
  CHECK_THROWS_AS(LaunderSharmaKEpsilon(p), InvalidParameter);
  p = {};
  p.max_substeps = 0;
  CHECK_THROWS_AS(LaunderSharmaKEpsilon(p), InvalidParameter);
}

TEST_CASE("Launder-Sharma channel at Re_tau 180, y1+ 1: u_tau and u+ (y+ >= 5) within 5 % of the DNS",
          "[cfd][turbulence][low-re][channel]") {
  // Reference: MKM (1999) chan180.means (Re_tau = 178.12), driven at its U_b+ (trapezoid), so the
  // DNS's u_tau is 1. 180 cells across: first cell centre at y+ 0.96.
  const Dns dns = read_dns("chan180_means.csv", 65);
  CHECK_THAT(dns.bulk(), WithinAbs(15.679, 1e-3));
  const auto r = run_turbulent_channel_with(low_re_case(178.12, dns.bulk(), 180), LaunderSharmaKEpsilon());
  REQUIRE(r.steady);
  double where = 0.0;
  const double err = max_error_outside_sublayer(r, dns, &where);
  std::printf(
      "Launder-Sharma Re_tau 180, 180 cells: u_tau %.5f (DNS 1), wall shear u_tau %.5f, y1+ %.3f, "
      "max u+ error (y+ >= 5) %.2f %% at y+ %.1f, %ld steps\n",
      r.friction_velocity, r.wall_friction_velocity, r.first_cell_y_plus, 100 * err, where, r.steps);
  // 5 %, the tolerance (measured: u_tau -2.86 %, u+ 4.64 % at y+ 120). The model-form
  // error of Launder-Sharma is of this size: grid-converged u_tau is ~6 % low (docs/turbulence.md).
  CHECK_THAT(r.friction_velocity, WithinRel(1.0, 0.05));
  CHECK(err < 0.05);
  // Momentum balance: the resolved wall shear (quadratic fit at the wall) equals the drive.
  CHECK_THAT(r.wall_friction_velocity, WithinRel(r.friction_velocity, 5e-3));
  // Integrated to the wall: the first cell is in the viscous sublayer and u+ = y+ there.
  CHECK_THAT(r.u_plus.front(), WithinRel(r.y_plus.front(), 0.01));
}

TEST_CASE("Launder-Sharma channel at Re_tau 395, y1+ 1: u_tau and u+ (y+ >= 5) within 5 % of the DNS",
          "[cfd][turbulence][low-re][channel]") {
  // MKM (1999) chan395.means (Re_tau = 392.24), 400 cells across (y1+ 0.96). dt <= 0.02 h/u_tau:
  // the segregated k-eps / momentum coupling does not settle at 0.05 on this grid (no steady state).
  const Dns dns = read_dns("chan395_means.csv", 129);
  auto c = low_re_case(392.24, dns.bulk(), 400);
  c.max_time_step = 0.02;
  const auto r = run_turbulent_channel_with(c, LaunderSharmaKEpsilon());
  REQUIRE(r.steady);
  double where = 0.0;
  const double err = max_error_outside_sublayer(r, dns, &where);
  std::printf(
      "Launder-Sharma Re_tau 395, 400 cells: u_tau %.5f (DNS 1), y1+ %.3f, max u+ error (y+ >= 5) "
      "%.2f %% at y+ %.1f, %ld steps\n",
      r.friction_velocity, r.first_cell_y_plus, 100 * err, where, r.steps);
  // Measured: u_tau -2.26 %, u+ 3.97 % at y+ 149.
  CHECK_THAT(r.friction_velocity, WithinRel(1.0, 0.05));
  CHECK(err < 0.05);
}

TEST_CASE("Launder-Sharma channel agrees with OpenFOAM v1912's LaunderSharmaKE on the same grids",
          "[cfd][turbulence][low-re][channel]") {
  // Peer values: bench/peers/openfoam/channel_kepsilon.py --model LaunderSharmaKE --re-tau 178.12
  // --ub 15.6787 --n N (simpleFoam, converged; 2026-12-15): u_tau 1.12702 (N = 72, y1+ 2.8),
  // 0.97428 (N = 180, y1+ 0.96). Both codes move the same way with the grid (the model is
  // grid-sensitive at y1+ ~ 3); the difference, the two discretisations' (OpenFOAM's Gauss-linear
  // gradients of sqrt(k) and of grad U, ours the quadratic through the wall value), shrinks with
  // refinement: 3 % at N = 72, 0.5 % at N = 180 (measured +1.93 %, -0.30 %).
  const Dns dns = read_dns("chan180_means.csv", 65);
  const auto coarse =
      run_turbulent_channel_with(low_re_case(178.12, dns.bulk(), 72), LaunderSharmaKEpsilon());
  const auto fine = run_turbulent_channel_with(low_re_case(178.12, dns.bulk(), 180), LaunderSharmaKEpsilon());
  REQUIRE(coarse.steady);
  REQUIRE(fine.steady);
  std::printf("Launder-Sharma vs OpenFOAM: N 72 %.5f (OpenFOAM 1.12702), N 180 %.5f (OpenFOAM 0.97428)\n",
              coarse.friction_velocity, fine.friction_velocity);
  CHECK_THAT(coarse.friction_velocity, WithinRel(1.12702, 0.03));
  CHECK_THAT(fine.friction_velocity, WithinRel(0.97428, 0.005));
}

TEST_CASE("Launder-Sharma channel, 3D with walls as solid cells, gives the box-wall solution",
          "[cfd][turbulence][low-re][channel]") {
  // k = 0 and eps~ = 0 on a masked wall face as on a box wall, nu_t = 0 on its edges: the same
  // solution to the solver tolerances, in 3D (periodic x and z, 3 x 60 x 3 cells).
  TurbulentChannelCase c = low_re_case(178.12, 15.6787, 60);
  c.cells_along = 3;
  c.end_time = 6.0;
  c.steady_tolerance = 0.0;  // the same steps for both
  const auto box = run_turbulent_channel_with(c, LaunderSharmaKEpsilon());
  c.walls = ChannelWalls::mask;
  const auto masked = run_turbulent_channel_with(c, LaunderSharmaKEpsilon());
  CHECK_THAT(masked.friction_velocity, WithinRel(box.friction_velocity, 1e-6));
  REQUIRE(masked.u_plus.size() == box.u_plus.size());
  for (std::size_t i = 0; i < box.u_plus.size(); ++i) {
    CHECK_THAT(masked.u_plus[i], WithinRel(box.u_plus[i], 1e-6));
    CHECK_THAT(masked.k_plus[i], WithinRel(box.k_plus[i], 1e-6));
  }
}

TEST_CASE("Launder-Sharma: homogeneous decay matches the exact solution (f2 = 1, D = E = 0 at high Rt)",
          "[cfd][turbulence][low-re]") {
  // No mean flow, no gradients, Rt = k^2/(nu eps) = 10: f2 = 1 - 0.3 e^-100 = 1, D = E = 0, so
  // k(t) = k0 (1 + (C2 - 1) eps0 t / k0)^(-1/(C2 - 1)) (Pope 2000, 10.4), first order in dt; and
  // one step 1000 time scales long keeps k, eps~ positive (Patankar sinks).
  const double k0 = 1e-2, e0 = 1e-2, c2 = 1.92, t_end = 2.0;
  auto exact = [&](double t) { return k0 * std::pow(1.0 + (c2 - 1.0) * e0 * t / k0, -1.0 / (c2 - 1.0)); };
  LaunderSharmaKEpsilon::Params p;
  p.initial_k = k0;
  p.initial_dissipation = e0;
  const MacGrid grid({2, 2, 2}, Vec3(1.0, 1.0, 1.0));
  std::vector<double> err;
  for (int n : {40, 80}) {
    IncompressibleFlow<rheology::Newtonian, LaunderSharmaKEpsilon> flow(
        grid, BoxBoundary{}, rheology::Newtonian({1e-3}), {}, SolidMask{}, LaunderSharmaKEpsilon(p));
    for (int s = 0; s < n; ++s) flow.step(t_end / n);
    err.push_back(std::abs(flow.turbulence().kinetic_energy(1, 1, 1) - exact(t_end)) / exact(t_end));
  }
  INFO("errors " << err[0] << " " << err[1]);
  CHECK(err[1] < 1e-2);
  CHECK_THAT(std::log2(err[0] / err[1]), WithinAbs(1.0, 0.1));
  IncompressibleFlow<rheology::Newtonian, LaunderSharmaKEpsilon> big(
      grid, BoxBoundary{}, rheology::Newtonian({1e-3}), {}, SolidMask{}, LaunderSharmaKEpsilon(p));
  big.step(1000.0);
  CHECK(big.turbulence().kinetic_energy(0, 0, 0) > 0.0);
  CHECK(big.turbulence().dissipation(0, 0, 0) > 0.0);
  CHECK(big.turbulence().kinetic_energy(0, 0, 0) < k0);
}
