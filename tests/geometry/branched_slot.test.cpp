// The branched slot of chapter 6 (geometry/branched_slot.hpp): Table 6.1's defaults, the fluid
// region and its faces, the flow split from the face fluxes, the DEM walls, insertion region and
// counters, and the composition into ResolvedSolver.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <variant>

#include "../fuzz/param_fuzz.hpp"
#include "proppant/cfd.hpp"
#include "proppant/correlations/reynolds.hpp"
#include "proppant/geometry.hpp"
#include "proppant/geometry/branched_slot.hpp"
#include "proppant/rheology.hpp"
#include "proppant/solver.hpp"

using namespace proppant;
using namespace proppant::geometry;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

static_assert(Geometry<BranchedSlot>);

namespace {
// Table 6.1 at 2 cells per diameter: a small grid for the flow tests.
BranchedSlot::Params small() {
  BranchedSlot::Params p;
  p.cells_per_diameter = 2;
  return p;
}

// Face fluxes [m^3/s] of a flow on the slot's grid: inlet (x_low), outlet 1 (x_high), outlet 2
// (y_high), and through the horizontal plane y = y_cut (faces of v at that j) inside the branch.
struct Fluxes {
  double inlet = 0, outlet1 = 0, outlet2 = 0, branch_cut = 0;
};
template <class Flow>
Fluxes fluxes(const Flow& flow, Index j_cut) {
  const auto& g = flow.grid();
  const double h = g.spacing(0);
  Fluxes f;
  for (Index k = 0; k < g.cells(2); ++k)
    for (Index j = 0; j < g.cells(1); ++j) {
      f.inlet += flow.velocity(0)(0, j, k) * h * h;
      f.outlet1 += flow.velocity(0)(g.cells(0), j, k) * h * h;
    }
  for (Index k = 0; k < g.cells(2); ++k)
    for (Index i = 0; i < g.cells(0); ++i) {
      f.outlet2 += flow.velocity(1)(i, g.cells(1), k) * h * h;
      f.branch_cut += flow.velocity(1)(i, j_cut, k) * h * h;
    }
  return f;
}
}  // namespace

TEST_CASE("Branched slot defaults are Table 6.1's, and Re_s (6.9) and the insertion rate (6.7) follow",
          "[geometry][branched-slot]") {
  const BranchedSlot s;
  const auto& p = s.params();
  CHECK(p.d_over_w1 == 0.1);
  CHECK(p.d_over_w2 == 0.2);
  CHECK(p.theta_deg == 60.0);
  CHECK(p.particle_diameter == 4e-4);
  CHECK(p.concentration == 0.15);
  CHECK(p.slot_reynolds == 1000.0);
  CHECK(p.consistency == 1e-3);
  CHECK(p.fluid_density == 1000.0);
  CHECK(p.particle_density == 2650.0);
  CHECK_THAT(s.width1(), WithinRel(4e-3, 1e-12));
  CHECK_THAT(s.width2(), WithinRel(2e-3, 1e-12));
  CHECK_THAT(s.height(), WithinRel(8e-4, 1e-12));  // H = 2 d (6.2.1)
  // Newtonian (6.9): Re_s = 2 W1 <u>(1 - c) rho / mu = 1000 -> <u>(1 - c) = 0.125 m/s.
  CHECK_THAT(s.modified_mean_velocity(), WithinRel(0.125, 1e-12));
  // The library's own (6.9) (correlations/reynolds.hpp) gives back Re_s, Newtonian and power law.
  CHECK_THAT(correlations::slot_reynolds_number(s.mean_velocity(), 0.15, s.width1(), 1000.0, 1e-3, 1.0),
             WithinRel(1000.0, 1e-12));
  BranchedSlot::Params pl;
  pl.flow_index = 0.6;
  pl.consistency = 0.01;
  const BranchedSlot shear_thinning(pl);
  CHECK_THAT(correlations::slot_reynolds_number(shear_thinning.mean_velocity(), 0.15, shear_thinning.width1(),
                                                1000.0, 0.01, 0.6),
             WithinRel(1000.0, 1e-10));
  // (6.7): m_dot = <u>(1 - c) c W1 H rho_p; ~1790 particles/s of 0.4 mm, ~900 in 0.5 s (6.2.3: ~1000).
  const double m_dot = 0.125 * 0.15 * 4e-3 * 8e-4 * 2650.0;
  CHECK_THAT(s.insertion_mass_rate(), WithinRel(m_dot, 1e-12));
  const double m_particle = 2650.0 * std::numbers::pi / 6.0 * std::pow(4e-4, 3);
  CHECK(0.5 * m_dot / m_particle == Approx(895.0).epsilon(0.01));
}

TEST_CASE("Branched slot grid and solid mask: the main slot and the branch are fluid, the rest solid",
          "[geometry][branched-slot]") {
  const BranchedSlot s;  // 4 cells per diameter
  const auto& g = s.grid();
  const double h = g.spacing(0), d = 4e-4;
  CHECK_THAT(h, WithinRel(d / 4, 1e-12));
  CHECK_THAT(g.spacing(1), WithinRel(h, 1e-12));
  CHECK_THAT(g.spacing(2), WithinRel(h, 1e-12));
  CHECK(g.cells(2) == 8);  // H = 2 d
  const auto mask = s.solid_mask();
  auto solid_at = [&](double x, double y) {
    return mask.solid(static_cast<Index>(x / h), static_cast<Index>(y / h), 0);
  };
  CHECK_FALSE(solid_at(0.5 * d, 0.5 * s.width1()));       // main slot, upstream
  CHECK_FALSE(solid_at(g.length(0) - 0.5 * d, 0.5 * h));  // main slot, downstream
  CHECK(solid_at(0.5 * d, s.width1() + 0.5 * d));         // above the slot, upstream
  CHECK(solid_at(g.length(0) - 0.2 * d, g.length(1) - 0.2 * d));
  // On the branch axis, halfway across, at 3 d along it: fluid; one opening length (W2 / sin
  // theta) to either side at the same height: solid.
  const double th = std::numbers::pi / 3.0;
  const Vec3 t(std::cos(th), std::sin(th), 0), n(std::sin(th), -std::cos(th), 0);
  const Vec3 mid = Vec3(s.opening_start(), s.width1(), 0) + 3 * d * t + 0.5 * s.width2() * n;
  REQUIRE(mid.y() > s.width1() + d);
  const double opening = s.opening_end() - s.opening_start();
  CHECK_FALSE(solid_at(mid.x(), mid.y()));
  CHECK(solid_at(mid.x() + opening, mid.y()));
  CHECK(solid_at(mid.x() - opening, mid.y()));
  // Faces: inlet and outlet 1 prescribed (outlet 1: the normal velocity only, zero-gradient
  // tangential velocity), the branch end at p = 0, no slip below, periodic z.
  CHECK(std::holds_alternative<cfd::Inflow>(s.boundary()[cfd::Face::x_low]));
  CHECK(std::holds_alternative<cfd::VelocityOutlet>(s.boundary()[cfd::Face::x_high]));
  CHECK(std::holds_alternative<cfd::ConstantPressure>(s.boundary()[cfd::Face::y_high]));
  CHECK(std::holds_alternative<cfd::NoSlipWall>(s.boundary()[cfd::Face::y_low]));
  CHECK(s.boundary().periodic(2));
  // The inlet is the laminar (3.1) profile: u_max = 1.5 <u> at mid-slot, 0 above the slot.
  CHECK_THAT(s.inlet().velocity(Vec3(0, 0.5 * s.width1(), 0), 0.0)[0],
             WithinRel(1.5 * s.mean_velocity(), 1e-12));
  CHECK(s.inlet().velocity(Vec3(0, s.width1() + h, 0), 0.0)[0] == 0.0);
  CHECK_THAT(s.outlet().velocity(Vec3(0, 0.5 * s.width1(), 0), 0.0)[0],
             WithinRel(0.8 * 1.5 * s.mean_velocity(), 1e-12));
}

TEST_CASE("Branched slot flow: exactly beta of the inflow leaves through the branch (face fluxes)",
          "[geometry][branched-slot][flow]") {
  // Reference: continuity. The inlet carries Q, outlet 1 (1 - beta) Q by construction, so the
  // branch outlet at p = 0 must carry beta Q; measured on the solved flow from the face fluxes
  // of the box face y_high and of a horizontal cut through the branch, within the 0.5 %.
  for (const SlotFlowRegime regime : {SlotFlowRegime::laminar, SlotFlowRegime::turbulent}) {
    for (const double beta : {0.2, 0.05}) {
      auto p = small();
      p.branch_fraction = beta;
      p.regime = regime;
      if (regime == SlotFlowRegime::turbulent) p.slot_reynolds = 4000.0;
      const BranchedSlot s(p);
      cfd::FlowParams fp;
      fp.density = p.fluid_density;
      Fluxes f;
      double divergence = 1.0, time = 0.0;
      auto run = [&](auto& flow) {
        for (int k = 0; k < 30; ++k) flow.step();
        f = fluxes(flow, s.grid().cells(1) - 3);
        divergence = flow.relative_divergence();
        time = flow.time();
      };
      if (regime == SlotFlowRegime::laminar) {
        cfd::IncompressibleFlow flow(s.grid(), s.boundary(), rheology::Newtonian({p.consistency}), fp,
                                     s.solid_mask());
        run(flow);
      } else {
        // Re_s 4000 with the low-Re closure (the first cell at y+ ~ 1 here), small steps.
        fp.max_time_step = 5e-5;
        cfd::IncompressibleFlow<rheology::Newtonian, cfd::LaunderSharmaKEpsilon> flow(
            s.grid(), s.boundary(), rheology::Newtonian({p.consistency}), fp, s.solid_mask());
        run(flow);
      }
      INFO("regime " << (regime == SlotFlowRegime::laminar ? "laminar" : "turbulent") << ", beta " << beta
                     << ": inlet " << f.inlet << ", outlet 1 " << f.outlet1 << ", branch " << f.outlet2
                     << ", cut " << f.branch_cut << ", t " << time);
      CHECK(f.inlet > 0.0);
      CHECK_THAT(f.outlet1 / f.inlet, WithinRel(1.0 - beta, 1e-12));
      CHECK_THAT(f.outlet2 / f.inlet, WithinRel(beta, 0.005));
      CHECK_THAT(f.branch_cut / f.inlet, WithinRel(beta, 0.005));
      CHECK(divergence < 1e-8);
      std::printf("branched slot split (%s, beta %.2f): %.8f, cut %.8f (error %.2e)\n",
                  regime == SlotFlowRegime::laminar ? "laminar" : "turbulent", beta, f.outlet2 / f.inlet,
                  f.branch_cut / f.inlet, std::abs(f.outlet2 / f.inlet / beta - 1.0));
    }
  }
}

TEST_CASE("Branched slot at theta 120 deg: the branch leans upstream, beta of the inflow leaves through it",
          "[geometry][branched-slot][flow]") {
  // Figure 6.8's third orientation. The fluid region, walls and counter 3 follow the axis
  // t = (cos theta, sin theta), now pointing upstream; the entrance corner furthest along t is
  // the upstream one, so counter 3 lies 2 d along t from it. Reference for the split: continuity,
  // as for 60 deg (the 0.5 %).
  auto p = small();
  p.theta_deg = 120.0;
  const double d = p.particle_diameter;
  for (const double beta : {0.2, 0.05}) {
    p.branch_fraction = beta;
    const BranchedSlot s(p);
    cfd::FlowParams fp;
    fp.density = p.fluid_density;
    // From rest, the first step's flow into the upstream-leaning branch exceeds the Courant limit
    // at the adaptive step of the at-rest field: cap it (the split is set by continuity each step).
    fp.max_time_step = 1e-4;
    cfd::IncompressibleFlow flow(s.grid(), s.boundary(), rheology::Newtonian({p.consistency}), fp,
                                 s.solid_mask());
    for (int k = 0; k < 30; ++k) flow.step();
    const Fluxes f = fluxes(flow, s.grid().cells(1) - 3);
    INFO("beta " << beta << ": inlet " << f.inlet << ", outlet 1 " << f.outlet1 << ", branch " << f.outlet2
                 << ", cut " << f.branch_cut);
    CHECK(f.inlet > 0.0);
    CHECK_THAT(f.outlet2 / f.inlet, WithinRel(beta, 0.005));
    CHECK_THAT(f.branch_cut / f.inlet, WithinRel(beta, 0.005));
    CHECK(flow.relative_divergence() < 1e-8);
    std::printf("branched slot split (theta 120, beta %.2f): %.8f (error %.2e)\n", beta, f.outlet2 / f.inlet,
                std::abs(f.outlet2 / f.inlet / beta - 1.0));
  }
  const BranchedSlot s(p);
  const double th = 2.0 * std::numbers::pi / 3.0, w1 = s.width1();
  const Vec3 t(std::cos(th), std::sin(th), 0), n(std::sin(th), -std::cos(th), 0);
  REQUIRE(t.x() < 0.0);
  // The branch's mid-line 3 d along the axis is fluid and upstream of the opening; one opening
  // length to either side is solid.
  const Vec3 mid = Vec3(s.opening_start(), w1, 0) + 3 * d * t + 0.5 * s.width2() * n;
  CHECK(mid.x() < s.opening_end());
  CHECK(s.fluid_distance(mid) > 0.4 * s.width2());
  const double opening = s.opening_end() - s.opening_start();
  CHECK(s.fluid_distance(mid + Vec3(opening, 0, 0)) < 0.0);
  CHECK(s.fluid_distance(mid - Vec3(opening, 0, 0)) < 0.0);
  // Walls W2 apart across the axis; counter 3 2 d along t from the upstream corner, inside the
  // branch, crossed in + by a particle moving up the branch, and below the box top.
  const auto walls = s.walls();
  const auto& up = std::get<dem::PolygonWall>(walls[2]);
  const auto& down = std::get<dem::PolygonWall>(walls[3]);
  // 1.5 d along t from the upstream corner is 1.5 d + W2 |cot(theta)| = 4.4 d from the downstream
  // one: within both walls' 5 d.
  const Vec3 on_axis = Vec3(s.opening_start(), w1, 0.4 * d) + 1.5 * d * t + 0.5 * s.width2() * n;
  CHECK_THAT(up.closest(on_axis).distance + down.closest(on_axis).distance, WithinRel(s.width2(), 1e-9));
  CHECK_THAT(s.branch_counter_distance(), WithinRel(2.0 * d, 1e-12));
  const auto c = s.counters();
  const Vec3 on3 =
      Vec3(s.opening_start(), w1, 0.4 * d) + s.branch_counter_distance() * t + 0.5 * s.width2() * n;
  CHECK(c[2].crossing(on3 - 1e-5 * t, on3 + 1e-5 * t) == 1);
  CHECK(s.fluid_distance(on3) > 0.0);
  CHECK(on3.y() > w1 + d);
  // Both ends of counter 3's segment across the branch lie past the entrance (y > W1 + d / 2)
  // and inside the box.
  const Vec3 end3 = Vec3(s.opening_start(), w1, 0) + s.branch_counter_distance() * t + s.width2() * n;
  CHECK(end3.y() > w1 + 0.5 * d);
  CHECK(end3.y() < s.grid().length(1));
  // The upstream lean may not reach the inlet: a long branch at 135 deg is refused, naming theta.
  auto q = p;
  q.theta_deg = 135.0;
  q.branch_length_over_d = 10.0;
  CHECK_THROWS_WITH(BranchedSlot(q), Catch::Contains("theta_deg"));
}

TEST_CASE("Branched slot DEM side: polygon walls with the opening, the insertion region and three counters",
          "[geometry][branched-slot][dem]") {
  const BranchedSlot s;
  const double d = 4e-4, w1 = s.width1();
  const auto dom = s.dem_domain();
  CHECK(dom.periodic(2));
  CHECK_FALSE(dom.periodic(0));
  CHECK_FALSE(dom.periodic(1));
  const auto walls = s.walls();
  REQUIRE(walls.size() == 4);
  const auto& upper = std::get<dem::PolygonSurface>(walls[1]);
  // A sphere under the upper wall before the opening touches it at its distance; one under the
  // opening's middle is at least half the opening from it (the hole is there).
  const Vec3 before(0.5 * s.opening_start(), w1 - 0.3 * d, 0.4 * d);
  CHECK_THAT(upper.closest(before).distance, WithinRel(0.3 * d, 1e-9));
  const Vec3 under(0.5 * (s.opening_start() + s.opening_end()), w1 - 0.3 * d, 0.4 * d);
  CHECK(upper.closest(under).distance > 0.45 * (s.opening_end() - s.opening_start()));
  // The branch walls are W2 apart across the branch axis.
  const auto& bw_up = std::get<dem::PolygonWall>(walls[2]);
  const auto& bw_down = std::get<dem::PolygonWall>(walls[3]);
  const double th = std::numbers::pi / 3.0;
  const Vec3 t(std::cos(th), std::sin(th), 0), n(std::sin(th), -std::cos(th), 0);
  const Vec3 on_axis = Vec3(s.opening_start(), w1, 0.4 * d) + 4 * d * t + 0.5 * s.width2() * n;
  CHECK_THAT(bw_up.closest(on_axis).distance + bw_down.closest(on_axis).distance,
             WithinRel(s.width2(), 1e-9));
  // Insertion: 2.5 d to 5 d before the opening, across the slot, at (6.7), x velocity <u>(1 - c).
  const auto ins = s.insertion_regions();
  REQUIRE(ins.size() == 1);
  CHECK_THAT(ins[0].hi.x(), WithinRel(s.opening_start() - 2.5 * d, 1e-12));
  CHECK_THAT(ins[0].lo.x(), WithinRel(s.opening_start() - 5.0 * d, 1e-12));
  CHECK(ins[0].lo.y() == 0.0);
  CHECK_THAT(ins[0].hi.y(), WithinRel(w1, 1e-12));
  CHECK_THAT(ins[0].mass_rate, WithinRel(s.insertion_mass_rate(), 1e-12));
  CHECK_THAT(ins[0].velocity.x(), WithinRel(0.125, 1e-12));
  CHECK(ins[0].radius == 0.5 * d);
  // Counters: a particle moving with the flow crosses each in the + direction; 2 and 3 delete.
  const auto c = s.counters();
  REQUIRE(c.size() == 3);
  const double x1 = s.opening_start() - d, x2 = s.opening_end() + 2 * d;
  CHECK(c[0].crossing(Vec3(x1 - 1e-5, 0.5 * w1, 0.4 * d), Vec3(x1 + 1e-5, 0.5 * w1, 0.4 * d)) == 1);
  CHECK(c[1].crossing(Vec3(x2 - 1e-5, 0.5 * w1, 0.4 * d), Vec3(x2 + 1e-5, 0.5 * w1, 0.4 * d)) == 1);
  const Vec3 on3 =
      Vec3(s.opening_start(), w1, 0.4 * d) + s.branch_counter_distance() * t + 0.5 * s.width2() * n;
  CHECK(c[2].crossing(on3 - 1e-5 * t, on3 + 1e-5 * t) == 1);
  CHECK(c[0].crossing(Vec3(x1 + 1e-5, 0.5 * w1, 0.4 * d), Vec3(x1 - 1e-5, 0.5 * w1, 0.4 * d)) == -1);
  // Counter 3 lies inside the branch (both ends in the fluid) and beyond the slot wall.
  CHECK(s.fluid_distance(on3) > 0.0);
  CHECK(on3.y() > w1 + d);
}

TEST_CASE("Branched slot parameters are validated, naming the parameter",
          "[geometry][branched-slot][errors]") {
  BranchedSlot::Params p;
  p.cells_per_diameter = 3;  // W1 / h = 30: fine
  CHECK_NOTHROW(BranchedSlot(p));
  p.d_over_w1 = 0.3;  // W1 / h = 10: fine
  CHECK_NOTHROW(BranchedSlot(p));
  p.d_over_w1 = 0.7;  // W1 / h = 4.29: walls off the cell faces
  CHECK_THROWS_WITH(BranchedSlot(p), Catch::Contains("W1 / h"));
  p = {};
  p.regime = SlotFlowRegime::turbulent;
  p.flow_index = 0.8;
  CHECK_THROWS_WITH(BranchedSlot(p), Catch::Contains("flow_index"));
  using P = BranchedSlot::Params;
  testing::ParamFuzz<P> fuzz("BranchedSlot", {});
  fuzz.positive("particle_diameter", &P::particle_diameter)
      .invalid_values("d_over_w1", &P::d_over_w1, {0.0, 1.0, -0.1, 1.5})
      .invalid_values("d_over_w2", &P::d_over_w2, {0.0, 1.0 + 1e-9, -0.1, 2.0})
      .in_range("theta_deg", &P::theta_deg, 15.0, 135.0)
      .invalid_values("concentration", &P::concentration, {-0.01, 0.63, 1.0})
      .positive("slot_reynolds", &P::slot_reynolds)
      .invalid_values("branch_fraction", &P::branch_fraction, {0.0, 1.0, -0.1, 2.0})
      .positive("fluid_density", &P::fluid_density)
      .positive("consistency", &P::consistency)
      .invalid_values("flow_index", &P::flow_index, {0.0, 2.0, -1.0})
      .positive("particle_density", &P::particle_density)
      .in_range("cells_per_diameter", &P::cells_per_diameter, 1, 64)
      .positive("height_over_d", &P::height_over_d)
      .positive("branch_length_over_d", &P::branch_length_over_d)
      .positive("insert_near_over_d", &P::insert_near_over_d);
  fuzz.run([](const P& q) { (void)BranchedSlot(q); });
}

TEST_CASE("Branched slot composes into ResolvedSolver: particles are inserted and the flow stays solenoidal",
          "[geometry][branched-slot][solver]") {
  using Solver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin,
                                coupling::FictitiousDomain<coupling::WithoutRotation>, BranchedSlot>;
  CHECK(Solver::name().find(", BranchedSlot>") != std::string::npos);
  // Table 6.1's H = 2 d: shorter than twice the DEM's cutoff (2.5 d), so the neighbour list keeps
  // every periodic image within reach (dem/neighbour_list.hpp, docs/dem.md).
  const BranchedSlot slot(small());
  REQUIRE(slot.height() == 2.0 * slot.diameter());
  Solver::Params p;
  p.flow.density = 1000.0;
  p.flow.max_time_step = 2e-4;
  p.dem.time_step = 2e-6;
  dem::Material m;
  m.density = 2650.0;
  Solver s(slot, rheology::Newtonian({1e-3}), {m}, p);
  CHECK_NOTHROW(s.dem().counter(2));
  CHECK_THROWS(s.dem().counter(3));
  while (s.time() < 3e-3) s.step();
  // 3 ms at ~1790 particles/s: about 5 inserted, moving downstream.
  INFO("t " << s.time() << ", particles " << s.particles().size());
  CHECK(s.particles().size() >= 3);
  CHECK(s.particles().velocity[0].x() > 0.0);
  CHECK(s.flow().relative_divergence() < 1e-6);
}
