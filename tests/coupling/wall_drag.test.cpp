// A sphere towed midway between two parallel walls in Stokes flow: the drag against Faxen's
// two-wall series (issue 11, Verification item 2), with its grid convergence. The cases are
// the functions of examples/11_resolved_verification/cases.hpp (the example runs the full
// study: d/W = 0.1 ... 0.5, both schemes, finer grids).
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
// The approach to a wall with the lubrication correction (item 4): lubrication_approach.test.cpp.
