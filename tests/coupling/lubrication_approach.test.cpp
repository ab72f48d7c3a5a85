// The resolved approach to a wall with the calibrated lubrication correction against Brenner's
// (1961) exact series, both schemes (issue 11, item 4). The case is approach_wall of
// examples/11_resolved_verification/cases.hpp; the full tables (4, 8, 16 cells/D) are in
// docs/coupling.md, "Lubrication below the grid".
#include <catch2/catch.hpp>

#include <cmath>

#include "../../examples/11_resolved_verification/cases.hpp"

using namespace proppant;
using namespace proppant::verification;
using Catch::Matchers::WithinRel;

namespace {
// Reference: Brenner (1961) exact series, lambda = F / (6 pi mu a U) = 21.586 / 11.459 / 5.305 /
// 3.205 / 2.126 at gap/a = 0.05 / 0.1 / 0.25 / 0.5 / 1. The sphere (8 cells/D) is held with its
// velocity towards the bottom wall of a 4 D high slot, lateral period 4 D, t = 0.3 W^2/nu,
// dt = 0.01 (cases.hpp). Tolerance 7 %: the worst measured error over both schemes is +5.2 %
// (DirectForcing at 1 a, where no correction acts: the resolved force itself, with the far
// wall's and the images' share), plus 2 % for the slot not being Brenner's half-space.
template <class Scheme>
WallApproach check_approach(const char* name) {
  WallApproach at_one_cell;  // gap 0.25 a = 1 cell at 8 cells/D
  for (const double gap : {0.05, 0.1, 0.25, 0.5, 1.0}) {
    const WallApproach r = approach_wall<Scheme>(8, gap, true);
    INFO(name << " gap/a = " << gap << ": lambda " << r.lambda << " (lubrication " << r.lubrication
              << "), Brenner " << r.brenner << ", error " << r.error());
    CHECK_THAT(r.lambda, WithinRel(r.brenner, 0.07));
    if (gap == 0.25) at_one_cell = r;
  }
  return at_one_cell;
}
}  // namespace

TEST_CASE(
    "Fictitious domain with the calibrated lubrication follows Brenner's approach within 7 % at 0.05-1 a",
    "[coupling][fictitious-domain][lubrication]") {
  // Measured (8 cells/D, interface stencil, resolved offset 0.55 cells, cut-off 2.5 cells):
  // -1.6 / +2.0 / +4.9 / +0.2 / +1.3 %. The classic form at 2 cells (the earlier default)
  // over-resisted by +21 % at 1 cell (0.25 a): the stencil's resolved force keeps rising below
  // the cut-off, so the part it resolves is counted twice.
  using FD = coupling::FictitiousDomain<coupling::WithRotation>;
  const WallApproach r = check_approach<FD>("FictitiousDomain");
  const double a = 0.125, h = 0.25 / 8, gap = 0.25 * a;
  const double classic = a / gap - a / (2.0 * h);  // 6 pi mu a^2 (1/h - 1/h_c) / (6 pi mu a U)
  INFO("resolved " << r.lambda - r.lubrication << ", + classic 2-cell form "
                   << r.lambda - r.lubrication + classic << ", Brenner " << r.brenner);
  CHECK(r.lambda - r.lubrication + classic > 1.15 * r.brenner);
}

TEST_CASE("Direct forcing with the calibrated lubrication follows Brenner's approach within 7 % at 0.05-1 a",
          "[coupling][direct-forcing][lubrication]") {
  // Measured (8 cells/D, classic form, cut-off 0.4 a): +0.3 / +1.5 / +4.3 / -2.1 / +5.2 %; without
  // the correction the resolved force stays near lambda = 4 below 2 cells (19 % of Brenner at 0.05 a).
  using DF = coupling::DirectForcing<>;
  check_approach<DF>("DirectForcing");
  const WallApproach bare = approach_wall<DF>(8, 0.1, false);
  INFO("without lubrication at gap/a = 0.1: lambda " << bare.lambda << ", Brenner " << bare.brenner);
  CHECK(bare.lambda < 0.5 * bare.brenner);
}
