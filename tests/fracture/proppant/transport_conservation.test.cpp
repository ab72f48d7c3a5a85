// Proppant transport on a given fracture grid: free-stream preservation, conservation and bounds
// under random (but slurry-balanced) hydraulic steps, input validation, checkpoint round trip.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "proppant/fracture/proppant/transport_models.hpp"
#include "proppant/io/checkpoint.hpp"
#include "transport_fixture.hpp"

using namespace proppant;
using namespace proppant::fracture;
using proppant::fracture::testing::HydraulicStep;
using proppant::fracture::testing::random_step;

namespace {

// The three face reconstructions, each with no settling and no slip (the free-stream case).
using TracerDonor = ProppantTransport<NoSettling, NoSlip, DonorCell>;
using TracerMinMod = ProppantTransport<NoSettling, NoSlip, Muscl<MinMod>>;
using TracerVanLeer = ProppantTransport<NoSettling, NoSlip, Muscl<VanLeer>>;

std::vector<double> random_widths(const TransportGrid& g, double lo, double hi, Rng& rng) {
  std::vector<double> w(static_cast<std::size_t>(g.cells()));
  for (auto& x : w) x = rng.uniform(lo, hi);
  return w;
}

// Give every cell a clean-fluid source large enough that its width does not shrink over the step,
// so that the contact constraint w >= m / c_max holds without a hydraulic solver.
void keep_widths_growing(const TransportGrid& g, HydraulicStep& s) {
  auto w1 = proppant::fracture::testing::balanced_end_width(g, s);
  for (Index k = 0; k < g.cells(); ++k) {
    const double loss = s.w0[static_cast<std::size_t>(k)] - w1[static_cast<std::size_t>(k)];
    if (loss > 0.0) s.sources.push_back({k, 1.01 * loss * g.cell_area() / s.dt, 0.0});
  }
  s.w1 = proppant::fracture::testing::balanced_end_width(g, s);
}

}  // namespace

// Reference: exact property of the scheme (transport.hpp, transport_grid.hpp): with h = 1 and no
// settling the proppant flux is c q_s, so a uniform c0 in cells and sources stays c0 whenever the
// widths and fluxes satisfy the slurry volume balance, including across sub-steps with widths
// interpolated in time. Tolerance 1e-13: rounding of ~100 sub-steps of O(1) sums.
TEMPLATE_TEST_CASE("A uniform concentration stays exactly uniform with h = 1 and no settling",
                   "[fracture][proppant][transport]", TracerDonor, TracerMinMod, TracerVanLeer) {
  const TransportGrid g{12, 8, 2.0, 1.5};
  Rng rng(7);
  const double c0 = 0.3;
  TestType tr(g);
  auto w = random_widths(g, 4e-3, 8e-3, rng);
  VecX m(g.cells());
  for (Index k = 0; k < g.cells(); ++k) m[k] = c0 * w[static_cast<std::size_t>(k)];
  tr.set_proppant_width(m);
  Index substeps = 0;
  for (int n = 0; n < 20; ++n) {
    auto s = random_step(g, w, 4e-5, 10.0, {{5, 1e-4, c0}, {40, 2e-4, c0}}, rng, 2e-3);
    REQUIRE(*std::min_element(s.w1.begin(), s.w1.end()) > 1e-3);
    substeps += tr.step(s.input()).substeps;
    const VecX c = tr.concentration(as_span(s.w1));
    CHECK((c.array() - c0).abs().maxCoeff() < 1e-13);
    w = s.w1;
  }
  CHECK(substeps > 40);  // the sub-stepping (and the interpolated widths) were exercised
}

// The same test must fail when the model does not preserve a uniform c: with the slip of (5.2),
// h = 1 - c < 1 for d/W <= 0.4, proppant lags the fluid and c changes (a check that the test
// above can fail).
TEST_CASE("With the slip h(c, d/W) a uniform concentration does not stay uniform",
          "[fracture][proppant][transport]") {
  const TransportGrid g{12, 8, 2.0, 1.5};
  Rng rng(7);
  const double c0 = 0.3;
  ProppantTransport<NoSettling, BlytonSlip> tr(g);
  auto w = random_widths(g, 4e-3, 8e-3, rng);
  VecX m(g.cells());
  for (Index k = 0; k < g.cells(); ++k) m[k] = c0 * w[static_cast<std::size_t>(k)];
  tr.set_proppant_width(m);
  auto s = random_step(g, w, 4e-5, 10.0, {{5, 1e-4, c0}}, rng);
  tr.step(s.input());
  const VecX c = tr.concentration(as_span(s.w1));
  CHECK((c.array() - c0).abs().maxCoeff() > 1e-3);
}

// Reference: conservation of proppant volume, eq. (5.10) with sources: stored = admitted, every
// step, to 1e-10 relative (the tolerance; rounding is ~1e-15). Bounds 0 <= c <= c_max
// (to 1e-12 relative) under settling, slip, packing, bridging and room-limited inflow.
TEMPLATE_TEST_CASE("Proppant volume is conserved and 0 <= c <= c_max at every step",
                   "[fracture][proppant][transport]", LiuSlipTransport<DonorCell>,
                   LiuSlipTransport<Muscl<VanLeer>>, StokesTransport<Muscl<MinMod>>) {
  const TransportGrid g{16, 10, 1.0, 0.5};
  Rng rng(11);
  TestType tr(g);
  const double cmax = tr.params().max_concentration;
  auto w = random_widths(g, 1.5e-3, 6e-3, rng);
  for (Index j = 0; j < g.nz; ++j) w[static_cast<std::size_t>(g.cell(9, j))] = 6e-4;  // a bridged column
  Index packed_seen = 0, limited = 0;
  std::vector<char> still_bridged(static_cast<std::size_t>(g.nz), 1);
  double screened = 0.0;
  for (int n = 0; n < 80; ++n) {
    auto s =
        random_step(g, w, 2e-6, 2.0, {{g.cell(2, 7), 2e-4, 0.45}, {g.cell(12, 3), 1e-4, 0.3}}, rng, 1e-4);
    keep_widths_growing(g, s);
    const TransportReport r = tr.step(s.input());
    limited += r.room_limited;
    screened += r.screened_out;
    const double stored = tr.stored_volume();
    INFO("step " << n << ": stored " << stored << ", admitted " << tr.admitted_volume());
    REQUIRE(std::abs(stored - tr.admitted_volume()) <= 1e-10 * tr.admitted_volume());
    REQUIRE(std::abs(r.injected - r.admitted - r.screened_out) <= 1e-15 * r.injected);
    const VecX& m = tr.proppant_width();
    for (Index k = 0; k < g.cells(); ++k) {
      const double wk = s.w1[static_cast<std::size_t>(k)];
      REQUIRE(m[k] >= 0.0);
      REQUIRE(m[k] <= cmax * wk * (1.0 + 1e-12));
      if (m[k] >= cmax * wk * (1.0 - 1e-9)) ++packed_seen;
    }
    // Bridged: proppant never enters a cell while it stays narrower than lambda_b d (the random
    // width changes may open it later).
    for (Index j = 0; j < g.nz; ++j) {
      const auto k = static_cast<std::size_t>(g.cell(9, j));
      still_bridged[static_cast<std::size_t>(j)] = still_bridged[static_cast<std::size_t>(j)] &&
                                                   std::max(s.w0[k], s.w1[k]) < tr.params().bridging_width();
      if (still_bridged[static_cast<std::size_t>(j)]) REQUIRE(m[static_cast<Index>(k)] == 0.0);
    }
    w = s.w1;
  }
  CHECK(std::count(still_bridged.begin(), still_bridged.end(), 1) > 0);
  CHECK(packed_seen > 0);  // packs formed (settling onto the bottom row)
  CHECK(limited > 0);      // and inflows were cut to the room left
  CHECK(tr.screened_out_volume() == Approx(screened).margin(1e-18));
}

TEST_CASE("Bad step input is rejected naming the quantity and the cell", "[fracture][proppant][transport]") {
  const TransportGrid g{4, 3, 1.0, 1.0};
  LiuSlipTransport<> tr(g);
  const std::vector<double> w(12, 5e-3);
  auto s = proppant::fracture::testing::static_step(g, w, 1.0);
  const auto message = [&](const HydraulicStep& bad) {
    try {
      tr.step(bad.input());
    } catch (const InvalidParameter& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  auto bad = s;
  bad.dt = 0.0;
  CHECK_THAT(message(bad), Catch::Contains("dt"));
  bad = s;
  bad.qx.pop_back();
  CHECK_THAT(message(bad), Catch::Contains("flux_x has 8 values") && Catch::Contains("needs 9"));
  bad = s;
  bad.w1[5] = std::nan("");
  CHECK_THAT(message(bad), Catch::Contains("width_end at cell (1, 1)"));
  bad = s;
  bad.qz[2] = INFINITY;
  CHECK_THAT(message(bad), Catch::Contains("flux_z[2]"));
  bad = s;
  bad.sources = {{12, 1e-3, 0.1}};
  CHECK_THAT(message(bad), Catch::Contains("sources[0].cell"));
  bad.sources = {{3, 1e-3, 0.6}};
  CHECK_THAT(message(bad), Catch::Contains("sources[0].concentration") && Catch::Contains("[0, 0.6)"));
  // The contact constraint: W^{n+1} below the pack width of a cell.
  VecX m = VecX::Zero(12);
  m[7] = 0.5 * 5e-3;
  tr.set_proppant_width(m);
  bad = s;
  bad.w1[7] = 3e-3;  // m / c_max = 4.17e-3
  CHECK_THAT(message(bad), Catch::Contains("width_end = 0.003 m at cell (3, 1) is below the pack width"));
  CHECK(message(s) == "accepted");
}

// Reference: io/checkpoint.hpp's contract (bitwise resume): save after 5 steps, restore into a
// fresh engine, and the next 5 steps give bit-identical proppant widths.
TEST_CASE("The transport state survives a checkpoint bit for bit", "[fracture][proppant][transport]") {
  const TransportGrid g{8, 6, 1.0, 0.5};
  Rng rng(3);
  auto w = random_widths(g, 3e-3, 6e-3, rng);
  std::vector<HydraulicStep> steps;
  for (int n = 0; n < 10; ++n) {
    steps.push_back(random_step(g, w, 1e-6, 1.0, {{g.cell(1, 4), 1e-4, 0.2}}, rng));
    keep_widths_growing(g, steps.back());
    w = steps.back().w1;
  }
  LiuSlipTransport<Muscl<VanLeer>> a(g), b(g);
  for (int n = 0; n < 5; ++n) a.step(steps[static_cast<std::size_t>(n)].input());
  const auto file = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "proppant_transport.ckpt";
  {
    io::CheckpointWriter out(file, "ProppantTransport", 1);
    out.section("transport", [&](io::BinaryOut& s) { a.save(s); });
    out.commit();
  }
  io::CheckpointReader in(file, "ProppantTransport", 1);
  in.section("transport", [&](io::BinaryIn& s) { b.load(s); });
  CHECK(b.time() == a.time());
  for (int n = 5; n < 10; ++n) {
    a.step(steps[static_cast<std::size_t>(n)].input());
    b.step(steps[static_cast<std::size_t>(n)].input());
  }
  CHECK((a.proppant_width() - b.proppant_width()).cwiseAbs().maxCoeff() == 0.0);
  CHECK(a.admitted_volume() == b.admitted_volume());
  LiuSlipTransport<> wrong(TransportGrid{8, 5, 1.0, 0.5});
  CHECK_THROWS_WITH(in.section("transport", [&](io::BinaryIn& s) { wrong.load(s); }),
                    Catch::Contains("nz differs"));
}
