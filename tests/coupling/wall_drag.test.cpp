// A sphere towed midway between two parallel walls in Stokes flow: the drag against Faxen's
// two-wall series (issue 11, Verification item 2), with its grid convergence. The cases are
// the functions of examples/11_resolved_verification/cases.hpp (the example runs the full
// study: d/W = 0.1 ... 0.5, both schemes, finer grids).
// The resolved approach to one wall with the lubrication correction against Brenner (item 4).
#include <catch2/catch.hpp>

#include <cmath>

#include "../../examples/11_resolved_verification/cases.hpp"

using namespace proppant;
using namespace proppant::verification;
using Catch::Matchers::WithinRel;

TEST_CASE("Faxen's two-wall series matches its tabulated values", "[coupling][wall-drag]") {
  // shared/reference/wall_corrections.md: 1.1111 / 1.4057 / 1.7918 at d/W = 0.1 / 0.3 / 0.5.
  CHECK_THAT(faxen_two_walls(0.1), WithinRel(1.1111, 2e-4));
  CHECK_THAT(faxen_two_walls(0.3), WithinRel(1.4057, 2e-4));
  CHECK_THAT(faxen_two_walls(0.5), WithinRel(1.7918, 2e-4));
}

TEST_CASE("Direct forcing gives Faxen's two-wall drag within 3 % at d/W = 0.3 and converges with the grid",
          "[coupling][direct-forcing][wall-drag]") {
  // Reference: Faxen's series (Happel & Brenner 1965), K = F / (3 pi mu d U) = 1.4057 at
  // d/W = 0.3. The sphere is held midway and translates at U (Re = 3e-4) with the net flux held
  // at zero; K of the unbounded slot is extrapolated from lateral periods 2 W and 3 W (the
  // images add c (W/L)^2, cases.hpp). Measured: K = 1.4533 / 1.4259 at d/h = 8.1 / 12
  // (+3.38 / +1.43 %), order 2.2; example 11 adds 1.4118 (+0.43 %) at d/h = 18 (order 2.9).
  // Tolerance: Faxen's 3 % of issue 11 at the finer grid; the time-convergence error at
  // t = 0.6 W^2/nu is about 0.2 % (cases.hpp), the series itself is given to 4 digits.
  const FaxenDrag coarse = faxen_drag<coupling::DirectForcing<>>(8, 0.3);
  const FaxenDrag fine = faxen_drag<coupling::DirectForcing<>>(12, 0.3);
  const double order = std::log(std::abs(coarse.error() / fine.error())) /
                       std::log(fine.narrow.d_over_h / coarse.narrow.d_over_h);
  INFO("K = " << coarse.k << " (d/h = " << coarse.narrow.d_over_h << ", L/W = 2 / 3: " << coarse.narrow.k
              << " / " << coarse.wide.k << "), " << fine.k << " (d/h = " << fine.narrow.d_over_h << ": "
              << fine.narrow.k << " / " << fine.wide.k << "); Faxen " << fine.faxen << "; errors "
              << coarse.error() << ", " << fine.error() << ", order " << order);
  CHECK(std::abs(fine.error()) < std::abs(coarse.error()));
  CHECK(order > 1.0);  // the retracted markers converge at about second order here
  CHECK_THAT(fine.k, WithinRel(fine.faxen, 0.03));
}

TEST_CASE(
    "Direct forcing with the lubrication correction follows Brenner's sphere-wall approach within 10 % at "
    "gaps of 0.05-1 radius",
    "[coupling][direct-forcing][lubrication]") {
  // Reference: Brenner (1961) exact series, lambda = F / (6 pi mu a U) = 21.586 / 11.459 /
  // 5.305 / 3.205 / 2.126 at gap/a = 0.05 / 0.1 / 0.25 / 0.5 / 1. The sphere (12 cells/D) is
  // held with its velocity towards the bottom wall of a 4 D high slot, lateral period 4 D
  // (cases.hpp). Measured with the correction (cut-off 2 cells = 0.33 a): -2.5 / -3.3 / -6.7 /
  // -7.0 / +2.1 %; without it the resolved force saturates near lambda = 4 below a gap of 2
  // cells (4.05 / 4.08 at 0.05 / 0.1 a: 19 % / 36 % of Brenner), the gap being unresolved and
  // the markers whose support reaches the wall off. Tolerance 10 %: the worst measured error
  // (-7 % at 0.5 a, where the correction is off and the resolved gap is 3 cells) plus the
  // far wall's and images' share (+2 % at 1 a). At 8 cells/D the errors are +2.6 / +5.9 / +13.8 /
  // -2.1 / +5.2 % (example 11).
  using DF = coupling::DirectForcing<>;
  for (const double gap : {0.05, 0.1, 0.25, 0.5, 1.0}) {
    const WallApproach r = approach_wall<DF>(12, gap, true);
    INFO("gap/a = " << gap << ": lambda " << r.lambda << " (lubrication " << r.lubrication << "), Brenner "
                    << r.brenner);
    CHECK_THAT(r.lambda, WithinRel(r.brenner, 0.10));
  }
  const WallApproach bare = approach_wall<DF>(12, 0.1, false);
  INFO("without lubrication at gap/a = 0.1: lambda " << bare.lambda << ", Brenner " << bare.brenner);
  CHECK(bare.lambda < 0.5 * bare.brenner);
}
