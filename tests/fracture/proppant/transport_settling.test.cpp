// Proppant transport: settling in a static slot against the exact (Kynch) solution, and bridging
// where the aperture falls below lambda_b d.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/fracture/proppant/transport_models.hpp"
#include "transport_fixture.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {

// The Table 5.1 particle (TransportParams' default): d = 0.3 mm, rho_p 2650, rho_f 1000, mu 1 cP.
constexpr double d = 3e-4, rho_p = 2650.0, rho_f = 1000.0, mu = 1e-3, g = 9.80665;

// Reference velocities typed from the formulas, independently of correlations/:
// (4.2) u_Stokes = d^2 (rho_p - rho_f) g / (18 mu);
// (5.1) u = u_Stokes * min(1, m mu^0.57 / (rho_f^0.29 (rho_p-rho_f)^0.29 d^0.86)) * (1 - 4.8c + 8.8c^2
//       - 5.9c^3) * (1 - 1.563 d/W + 0.563 (d/W)^2), m = 18 * 0.153 * g^-0.29 (the intermediate law
//       of Perry's handbook over Stokes' law; correlations/liu_settling.hpp).
double stokes_reference() { return d * d * (rho_p - rho_f) * g / (18.0 * mu); }
double liu_reference(double c, double w) {
  const double m = 18.0 * 0.153 * std::pow(g, -0.29);
  const double inertia =
      std::min(1.0, m * std::pow(mu, 0.57) /
                        (std::pow(rho_f, 0.29) * std::pow(rho_p - rho_f, 0.29) * std::pow(d, 0.86)));
  const double x = d / w;
  return stokes_reference() * inertia * (1.0 - 4.8 * c + 8.8 * c * c - 5.9 * c * c * c) *
         (1.0 - 1.563 * x + 0.563 * x * x);
}

// Height of the suspension top: the highest level where c falls through c0/2 (linear between
// cell centres), scanning down from the top of the column.
double interface_height(const TransportGrid& grid, const VecX& c, double c0) {
  for (Index j = grid.nz - 1; j > 0; --j) {
    const double hi = c[grid.cell(0, j)], lo = c[grid.cell(0, j - 1)];
    if (hi < 0.5 * c0 && lo >= 0.5 * c0) return grid.z_centre(j - 1) + grid.hz * (lo - 0.5 * c0) / (lo - hi);
  }
  return grid.z_centre(grid.nz - 1);
}

// Height of the pack: cells at or above c0 below the suspension count by (c - c0) / (c_max - c0).
double pack_height(const TransportGrid& grid, const VecX& c, double c0, double cmax) {
  double h = 0.0;
  for (Index j = 0; j < grid.nz / 2; ++j)
    h += grid.hz * std::max(0.0, (c[grid.cell(0, j)] - c0) / (cmax - c0));
  return h;
}

template <class Transport>
void check_settling_column(double u_expected, const char* label) {
  // One column, 1 m tall in 200 cells, 5 mm wide, static; uniform c0 = 0.2 at t = 0.
  const TransportGrid grid{1, 200, 0.1, 0.005};
  const double c0 = 0.2, w = 5e-3, height = 1.0;
  Transport tr(grid);
  const double cmax = tr.params().max_concentration;
  tr.set_proppant_width(VecX::Constant(grid.cells(), c0 * w));
  const std::vector<double> widths(static_cast<std::size_t>(grid.cells()), w);
  // Kynch: the top falls at u(c0), the pack rises at c0 u / (c_max - c0); they meet at t_meet.
  const double t_meet = height / (u_expected * (1.0 + c0 / (cmax - c0)));
  double t = 0.0;
  for (double frac : {0.2, 0.4, 0.6, 0.8}) {
    const auto s = proppant::fracture::testing::static_step(grid, widths, frac * t_meet - t);
    tr.step(s.input());
    t = frac * t_meet;
    const VecX c = tr.concentration(as_span(widths));
    const double top = interface_height(grid, c, c0), top_exact = height - u_expected * t;
    const double pack = pack_height(grid, c, c0, cmax), pack_exact = c0 * u_expected * t / (cmax - c0);
    INFO(label << " at t = " << t << " s: top " << top << " (exact " << top_exact << "), pack " << pack
               << " (exact " << pack_exact << ")");
    // The upwind-smeared front keeps its half-level within half a cell of the exact position
    // (numerical diffusion spreads it symmetrically about the exact front to O(h); measured <= 0.09
    // cells); the pack is fed by the flux c0 u of the suspension above it, exact in the scheme, so
    // it grows exactly, up to the tail of the smeared top reaching it (>= 4 smear widths away at
    // 0.8 t_meet: below 1e-6 relative; measured <= 1e-7).
    CHECK(std::abs(top - top_exact) < 0.5 * grid.hz);
    CHECK(pack == Approx(pack_exact).epsilon(1e-6));
  }
}

}  // namespace

// Reference: the batch-settling solution of Kynch (Trans. Faraday Soc. 48 (1952) 166): a uniform
// suspension in a closed column keeps c0 between a top interface falling at u_set(c0) and a pack
// (c_max) rising at c0 u_set / (c_max - c0), with u_set of (4.2) and (5.1) typed in above.
TEST_CASE("A settling front in a static slot falls at u_set: Stokes and Liu's corrected Stokes",
          "[fracture][proppant][transport][settling]") {
  check_settling_column<StokesTransport<>>(stokes_reference(), "Stokes, donor cell");
  check_settling_column<StokesSlipTransport<Muscl<VanLeer>>>(stokes_reference(), "Stokes + h, van Leer");
  check_settling_column<LiuTransport<>>(liu_reference(0.2, 5e-3), "Liu, donor cell");
  check_settling_column<LiuSlipTransport<Muscl<MinMod>>>(liu_reference(0.2, 5e-3), "Liu + h, minmod");
  // The two laws differ for this proppant (the inertial cap binds: Re_p of Stokes' velocity is 24).
  CHECK(liu_reference(0.2, 5e-3) < 0.25 * stokes_reference());
}

// Reference: the bridging rule (transport_params.hpp): no proppant crosses an edge whose narrower
// side is below lambda_b d. A slot whose width falls linearly along x from 3 mm to 0.3 mm with
// slurry flowing towards the narrow end: the proppant front stops at the first cell narrower than
// lambda_b d = 0.9 mm (lambda_b = 3), cells up to there pack, and the injection screens out; with
// lambda_b = 1 the same proppant reaches further.
TEST_CASE("Bridging stops the proppant front where the width falls below lambda_b d",
          "[fracture][proppant][transport][bridging]") {
  const TransportGrid grid{40, 1, 0.05, 1.0};
  std::vector<double> w(40);
  for (Index i = 0; i < 40; ++i)
    w[static_cast<std::size_t>(i)] = 3e-3 - 2.7e-3 * static_cast<double>(i) / 39.0;
  Index first_bridged = 0;
  while (w[static_cast<std::size_t>(first_bridged)] >= 9e-4) ++first_bridged;
  REQUIRE(first_bridged == 31);
  const auto run = [&](double lambda_b) {
    TransportParams p;
    p.bridging_factor = lambda_b;
    ProppantTransport<NoSettling, BlytonSlip> tr(grid, p);
    auto s = proppant::fracture::testing::static_step(grid, w, 5.0);
    std::fill(s.qx.begin(), s.qx.end(),
              2e-4);  // m^2/s along +x (the fluid leaves through the tip: no width change is implied here)
    s.sources = {{0, 2e-4, 0.3}};
    double screened = 0.0;
    for (int n = 0; n < 400; ++n) screened += tr.step(s.input()).screened_out;
    CHECK(tr.stored_volume() == Approx(tr.admitted_volume()).epsilon(1e-12));
    return std::pair{tr.proppant_width(), screened};
  };
  const auto [m3, screened3] = run(3.0);
  for (Index i = first_bridged; i < 40; ++i) CHECK(m3[i] == 0.0);
  for (Index i = 0; i < first_bridged; ++i)
    CHECK(m3[i] == Approx(0.6 * w[static_cast<std::size_t>(i)]).epsilon(1e-9));
  CHECK(screened3 > 0.0);
  const auto [m1, screened1] = run(1.0);
  CHECK(m1[first_bridged] > 0.0);
  CHECK(m1.sum() > m3.sum());
}
