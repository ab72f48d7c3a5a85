// Slurry rheology policies (Keck, Krieger-Dougherty), edge fluxes (5.8)-(5.9), pack helpers
// (contact width, propped width and length, Kozeny-Carman), and the roles' concepts both ways.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/correlations/slurry.hpp"
#include "proppant/fracture/proppant/pack.hpp"
#include "proppant/fracture/proppant/slurry_rheology.hpp"
#include "proppant/fracture/proppant/transport_models.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {
// What a user writes to plug in Shah's (1993) correlations (coefficients not public; these
// numbers are placeholders for the shape only).
struct ShahLikeSlurry {
  static constexpr std::string_view name() { return "Shah-like (user)"; }
  double flow_index(double c) const { return 0.5 - 0.2 * c; }
  double consistency(double c) const { return 0.2 * std::exp(3.0 * c); }
};
}  // namespace

static_assert(SettlingModel<NoSettling> && SettlingModel<StokesSettling> && SettlingModel<LiuSettling>);
static_assert(!SettlingModel<NoSlip> && !SettlingModel<int>);
static_assert(SlipModel<NoSlip> && SlipModel<BlytonSlip>);
static_assert(!SlipModel<StokesSettling> && !SlipModel<double>);
static_assert(Reconstruction<DonorCell> && Reconstruction<Muscl<MinMod>> && Reconstruction<Muscl<VanLeer>>);
static_assert(!Reconstruction<VanLeer> && !Reconstruction<int>);
static_assert(SlurryRheology<KeckSlurry> && SlurryRheology<KriegerDoughertySlurry> &&
              SlurryRheology<ShahLikeSlurry>);
static_assert(!SlurryRheology<KeckViscosity> && !SlurryRheology<NoSlip>);
static_assert(RelativeViscosityLaw<KeckViscosity> && RelativeViscosityLaw<KriegerDougherty>);
static_assert(!RelativeViscosityLaw<KeckSlurry>);

// Reference: the published formulas, evaluated by hand at c_s = c_m = 0.6:
// Keck et al. (1992) [1 + 1.25 c / (1 - c/0.6)]^2: c = 0.1 -> 1.15^2 = 1.3225, 0.3 -> 1.75^2 = 3.0625,
// 0.5 -> 4.75^2 = 22.5625. Krieger & Dougherty (1959) (1 - c/0.6)^-1.5: c = 0.1 -> (5/6)^-1.5 =
// 1.3145341380, 0.3 -> 2^1.5 = 2.8284271247, 0.5 -> 6^1.5 = 14.6969384567. Exact arithmetic: 1e-14.
TEST_CASE("Keck and Krieger-Dougherty relative viscosities match the published formulas",
          "[fracture][proppant][rheology]") {
  const KeckViscosity keck;
  const KriegerDougherty kd;
  CHECK(keck.relative_viscosity(0.0) == 1.0);
  CHECK(keck.relative_viscosity(0.1) == Approx(1.3225).epsilon(1e-14));
  CHECK(keck.relative_viscosity(0.3) == Approx(3.0625).epsilon(1e-14));
  CHECK(keck.relative_viscosity(0.5) == Approx(22.5625).epsilon(1e-14));
  CHECK(kd.relative_viscosity(0.0) == 1.0);
  CHECK(kd.relative_viscosity(0.1) == Approx(1.3145341380).epsilon(1e-10));
  CHECK(kd.relative_viscosity(0.3) == Approx(2.8284271247).epsilon(1e-10));
  CHECK(kd.relative_viscosity(0.5) == Approx(14.6969384567).epsilon(1e-10));
  // Both reduce to Einstein's dilute limit mu_r = 1 + 2.5 c (Einstein 1906): slope 2.5 at c = 0.
  const double eps = 1e-7;
  CHECK((keck.relative_viscosity(eps) - 1.0) / eps == Approx(2.5).epsilon(1e-5));
  CHECK((kd.relative_viscosity(eps) - 1.0) / eps == Approx(2.5).epsilon(1e-5));
  // Out of range: at or beyond the packing fraction, named.
  CHECK_THROWS_WITH(keck.relative_viscosity(0.6), Catch::Contains("KeckViscosity: concentration = 0.6"));
  CHECK_THROWS_WITH(KriegerDougherty({0.64, -1.0}), Catch::Contains("intrinsic_viscosity"));
  // The slurry policy: n unchanged, k = k_f mu_r.
  KeckSlurry::Params p;
  p.fluid_consistency = 0.3;
  p.fluid_flow_index = 0.45;
  const KeckSlurry s(p);
  CHECK(s.flow_index(0.3) == 0.45);
  CHECK(s.consistency(0.3) == Approx(0.3 * 3.0625).epsilon(1e-14));
  CHECK(KeckSlurry{}.consistency(0.0) == Approx(1e-3));  // 1 cP slickwater
}

// Reference: (5.9) evaluated from the phase velocities (correlations::slurry_mass_flux, with
// <u_f> = q_s / (W ((1-c) + c h)) and <u_p> = h <u_f>) against the edge-flux form used by the
// transport, rho_f q_f + rho_p q_p; and the two limits h = 1 (q_p = c q_s) and h = 0 (q_p = 0).
TEST_CASE("Edge mass and volume fluxes agree with (5.8)-(5.9)", "[fracture][proppant][rheology]") {
  const double q = 3e-4, w = 4e-3, rho_f = 1000.0, rho_p = 2650.0;
  for (double c : {0.0, 0.1, 0.35, 0.55}) {
    for (double h : {0.0, 0.6, 1.0, 1.07}) {
      const double uf = q / (w * ((1.0 - c) + c * h)), up = h * uf;
      const double reference = w * correlations::slurry_mass_flux(c, rho_f, uf, rho_p, up);
      CHECK(slurry_mass_flux(q, c, h, rho_f, rho_p) == Approx(reference).epsilon(1e-13));
      CHECK(proppant_volume_flux(q, c, h) + fluid_volume_flux(q, c, h) == Approx(q).epsilon(1e-15));
    }
    CHECK(proppant_volume_flux(q, c, 1.0) == Approx(c * q).epsilon(1e-15));
    CHECK(proppant_volume_flux(q, c, 0.0) == 0.0);
    CHECK(slurry_density(c, rho_f, rho_p) == Approx((1.0 - c) * rho_f + c * rho_p).epsilon(1e-15));
  }
}

// Reference: Kozeny-Carman by hand, d = 0.3 mm, phi = 0.4, s = 1: (3e-4)^2 / 180 * 0.064 / 0.36 =
// 8.8889e-11 m^2 (90 darcy; the order of published 40/70 sand-pack permeabilities at low stress).
// Propped width and length: a hand-made placement with exact answers.
TEST_CASE("Pack helpers: contact width, propped width and length, pack permeability",
          "[fracture][proppant][pack]") {
  CHECK(pack_permeability(3e-4, 0.6) == Approx(9e-8 / 180.0 * 0.064 / 0.36).epsilon(1e-14));
  CHECK(pack_permeability(3e-4, 0.6, 0.5) == Approx(0.25 * pack_permeability(3e-4, 0.6)).epsilon(1e-14));
  CHECK_THROWS_WITH(pack_permeability(3e-4, 0.6, 1.2), Catch::Contains("sphericity = 1.2"));

  // 6 columns x 4 rows, 2 m x 1 m cells; proppant in the bottom two rows of columns 0..3.
  const TransportGrid g{6, 4, 2.0, 1.0};
  VecX m = VecX::Zero(g.cells());
  for (Index i = 0; i < 4; ++i) m[g.cell(i, 0)] = m[g.cell(i, 1)] = 0.6 * 3e-3;  // packed 3 mm
  m[g.cell(4, 0)] = 0.6 * 1e-4;                                                  // a trace
  const VecX wmin = pack_width(m, 0.6);
  CHECK(wmin[g.cell(2, 1)] == Approx(3e-3).epsilon(1e-15));
  const VecX avg = height_averaged_propped_width(g, m, 0.6);
  CHECK(avg[0] == Approx(1.5e-3).epsilon(1e-15));
  CHECK(avg[4] == Approx(0.25e-4).epsilon(1e-12));
  CHECK(avg[5] == 0.0);
  // From a wellbore at x = 0: columns 0..3 reach 1.5 mm, their outer edge is at 8 m.
  CHECK(propped_length(g, m, 0.6, 3e-4, 0.0) == Approx(8.0).epsilon(1e-15));
  CHECK(propped_length(g, m, 0.6, 1e-5, 0.0) == Approx(10.0).epsilon(1e-15));  // the trace counts
  CHECK(propped_length(g, m, 0.6, 1e-2, 0.0) == 0.0);
  // The engine's minimum_width() is the same pack width.
  LiuSlipTransport<> tr(g);
  tr.set_proppant_width(m);
  CHECK((tr.minimum_width() - wmin).cwiseAbs().maxCoeff() == 0.0);
}
