// The study geometries of chapters 3 and 4 (Slot, UniformFlow, SettlingColumn): they model the
// Geometry concept, compose into ResolvedSolver, lay out the dissertation's domains, and give
// the right single-phase flow (Poiseuille (3.1) in the slot, Newtonian and power-law; a uniform
// mean in the periodic box; a column whose fluid stays at rest and carries no net flux).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/cfd/incompressible_flow.hpp"
#include "proppant/correlations/reynolds.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/geometry.hpp"
#include "proppant/rheology.hpp"
#include "proppant/solver.hpp"

using namespace proppant;
using namespace proppant::geometry;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

static_assert(Geometry<Slot> && DrivenGeometry<Slot> && SeededGeometry<Slot>);
static_assert(Geometry<UniformFlow> && DrivenGeometry<UniformFlow> && SeededGeometry<UniformFlow>);
static_assert(Geometry<SettlingColumn> && DrivenGeometry<SettlingColumn> && SeededGeometry<SettlingColumn>);
static_assert(!DrivenGeometry<Box> && !SeededGeometry<Box>);

namespace {
// Steady single-phase flow of a geometry's box under its own faces and drive, from a plug at
// the mean velocity; returns the x velocity across y at the middle of x and z.
template <class Fluid>
std::vector<double> steady_profile(const Slot& slot, const Fluid& fluid, double dt, int steps) {
  cfd::FlowParams fp;
  fp.density = slot.params().fluid_density;
  cfd::IncompressibleFlow flow(slot.grid(), slot.boundary(), fluid, fp);
  flow.set_drive(slot.drive());
  const double u0 = slot.modified_velocity();
  flow.set_velocity([&](const Vec3&) { return Vec3(u0, 0.0, 0.0); });
  for (int s = 0; s < steps; ++s) flow.step(dt);
  CHECK_THAT(flow.bulk_velocity(0), WithinRel(u0, 1e-10));
  std::vector<double> u;
  const auto n = slot.grid().cells();
  for (Index j = 0; j < n[1]; ++j) u.push_back(flow.velocity(0)(n[0] / 2, j, n[2] / 2));
  return u;
}

// max |v| over the first n cells' faces of component c (ghosts excluded).
double max_abs(const Field3<double>& f, const std::array<Index, 3>& n, double offset = 0.0) {
  double m = 0.0;
  for (Index k = 0; k < n[2]; ++k)
    for (Index j = 0; j < n[1]; ++j)
      for (Index i = 0; i < n[0]; ++i) m = std::max(m, std::abs(f(i, j, k) - offset));
  return m;
}

double profile_error(const Slot& slot, const std::vector<double>& u) {
  const double h = slot.grid().spacing(1);
  double worst = 0.0;
  for (std::size_t j = 0; j < u.size(); ++j)
    worst = std::max(worst, std::abs(u[j] - slot.profile((static_cast<double>(j) + 0.5) * h)));
  return worst / slot.max_velocity();
}
}  // namespace

TEST_CASE("The default slot is the dissertation's domain: 9d x W x 6d at Re_s 1000", "[geometry][slot]") {
  const Slot s;
  const double d = 4e-4;
  CHECK(s.grid().cells() == std::array<Index, 3>{72, 80, 48});  // 8 cells per diameter, W = 10 d
  CHECK_THAT(s.width(), WithinRel(10 * d, 1e-14));
  CHECK_THAT(s.lengths().x(), WithinRel(9 * d, 1e-12));
  CHECK_THAT(s.lengths().z(), WithinRel(6 * d, 1e-12));
  // Re_s recomputed with the correlation layer's (3.5) from <u_f> = U / (1 - c).
  CHECK_THAT(correlations::slot_reynolds_number(s.mean_fluid_velocity(), 0.15, s.width(), 1000.0, 1e-3, 1.0),
             WithinRel(1000.0, 1e-12));
  CHECK_THAT(s.modified_velocity(), WithinRel(0.125, 1e-12));  // section 3.3: <u_f>(1 - c) = 0.125 m/s
  CHECK(s.boundary().periodic(0));
  CHECK(std::holds_alternative<cfd::NoSlipWall>(s.boundary().at(1, 0)));
  CHECK(s.boundary().periodic(2));
  CHECK(std::get<cfd::FlowRateControl>(s.drive()).bulk_velocity == s.modified_velocity());
  CHECK(s.walls().size() == 2);
  CHECK(s.dem_domain().periodic(0));
  CHECK(s.dem_domain().periodic(2));
  CHECK(!s.dem_domain().periodic(1));
  CHECK(s.counters().size() == 1);
  CHECK(s.counters()[0].normal().isApprox(Vec3::UnitX()));
  // A power-law slot at the same Re_s: (3.5) with n = 0.2 holds.
  SlotParams p;
  p.flow_index = 0.2;
  p.consistency = 0.1;
  const Slot pl(p);
  CHECK_THAT(correlations::slot_reynolds_number(pl.mean_fluid_velocity(), 0.15, pl.width(), 1000.0, 0.1, 0.2),
             WithinRel(1000.0, 1e-12));
}

TEST_CASE("Slot seeding: the count of c, no overlap, one radius inside the walls", "[geometry][slot]") {
  SlotParams p;
  p.diameter_over_width = 0.5;
  p.concentration = 0.15;
  const Slot s(p);
  Rng rng(7);
  const auto x = dem::seed_random(s.seeding(), rng);
  const double r = 2e-4, vp = 4.0 / 3.0 * pi * r * r * r;
  const Vec3 L = s.lengths();
  CHECK(static_cast<double>(x.size()) == std::round(0.15 * L.prod() / vp));
  for (std::size_t i = 0; i < x.size(); ++i) {
    CHECK(x[i].y() >= r);
    CHECK(x[i].y() <= s.width() - r);
    for (std::size_t j = i + 1; j < x.size(); ++j) CHECK((x[i] - x[j]).norm() >= 2 * r);
  }
}

TEST_CASE("The dissertation's slot arrangement: inlet (3.1), outlet p = 0, DEM inset 2d, porous walls",
          "[geometry][slot]") {
  SlotParams p;
  p.inlet = SlotInlet::inflow_outflow;
  p.leak_velocity = 1e-5;  // 3.3.2: four orders of magnitude below <u_f>
  const Slot s(p);
  CHECK(std::holds_alternative<cfd::Inflow>(s.boundary().at(0, 0)));
  CHECK(std::holds_alternative<cfd::Outflow>(s.boundary().at(0, 1)));
  CHECK(std::get<cfd::PorousWall>(s.boundary().at(1, 0)).leak_velocity == 1e-5);
  CHECK(std::holds_alternative<cfd::NoDrive>(s.drive()));
  const auto& in = std::get<cfd::Inflow>(s.boundary().at(0, 0));
  CHECK_THAT(in.velocity(Vec3(0, 0.5 * s.width(), 0), 0.0).x(), WithinRel(s.max_velocity(), 1e-14));
  CHECK_THAT(s.dem_domain().lo().x(), WithinRel(8e-4, 1e-12));
  CHECK_THAT(s.dem_domain().length().x(), WithinRel(5 * 4e-4, 1e-12));  // Appendix B: 5d DEM domain
}

TEST_CASE("A periodic slot reaches Poiseuille flow (3.1): Newtonian and power-law within 0.5 % of u_max",
          "[geometry][slot][cfd]") {
  // A short slot (1d x W x 1d; the flow is x- and z-invariant), d/W = 0.25 at 8 cells per d:
  // 32 cells across. Started from a plug at the mean velocity, held there by the controller.
  SlotParams p;
  p.diameter_over_width = 0.25;
  p.length_diameters = 1.0;
  p.height_diameters = 1.0;
  p.slot_reynolds = 1.0;
  SECTION("Newtonian") {
    const Slot s(p);
    // Viscous time W^2 / nu = 2.56 s; slowest mode decays as exp(-pi^2 nu t / W^2): 3 s -> 1e-5.
    const auto u = steady_profile(s, rheology::Newtonian({1e-3}), 0.01, 300);
    const double e = profile_error(s, u);
    INFO("max |u - (3.1)| / u_max = " << e);
    CHECK(e < 5e-3);
    CHECK(e > 0.0);
  }
  SECTION("power law n = 0.5") {
    p.flow_index = 0.5;
    p.consistency = 0.01;
    const Slot s(p);
    rheology::PowerLaw::Params pl;
    pl.consistency = 0.01;
    pl.flow_index = 0.5;
    const auto u = steady_profile(s, rheology::PowerLaw(pl), 0.005, 400);
    const double e = profile_error(s, u);
    INFO("max |u - (3.1)| / u_max = " << e);
    CHECK(e < 5e-3);
  }
}

TEST_CASE("The uniform-flow box is fully periodic and carries a uniform mean", "[geometry][uniform]") {
  const UniformFlow g;
  CHECK(g.grid().cells() == std::array<Index, 3>{72, 48, 48});
  for (int a = 0; a < 3; ++a) {
    CHECK(g.boundary().periodic(a));
    CHECK(g.dem_domain().periodic(a));
  }
  CHECK(g.walls().empty());
  CHECK_THAT(
      correlations::uniform_flow_particle_reynolds_number(4e-4, g.mean_fluid_velocity(), 0.15, 1000.0, 1e-3),
      WithinRel(10.0, 1e-12));
  // Single phase from rest, small box: the controller makes it uniform at U, and it stays.
  UniformFlowParams p;
  p.length_diameters = p.width_diameters = p.height_diameters = 1.0;
  const UniformFlow small(p);
  cfd::FlowParams fp;
  cfd::IncompressibleFlow flow(small.grid(), small.boundary(), rheology::Newtonian({1e-3}), fp);
  flow.set_drive(small.drive());
  for (int s = 0; s < 5; ++s) flow.step(1e-3);
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    worst = std::max(
        worst, max_abs(flow.velocity(c), small.grid().cells(), c == 0 ? small.modified_velocity() : 0.0));
  CHECK(worst < 1e-12 * small.modified_velocity());
}

TEST_CASE("The settling column: open or closed ends, inner walls, seeding at the top", "[geometry][column]") {
  const SettlingColumn open;
  const double d = 4e-4;
  CHECK(open.grid().cells() == std::array<Index, 3>{40, 10, 480});
  CHECK(std::holds_alternative<cfd::ConstantPressure>(open.boundary().at(2, 0)));
  CHECK(open.boundary().periodic(0));
  CHECK(open.walls().size() == 4);  // slot walls + inner walls
  CHECK(!open.dem_domain().periodic(0));
  CHECK(open.counters()[0].action() == dem::CounterAction::count_and_delete);
  CHECK(open.counters()[0].normal().isApprox(-Vec3::UnitZ()));
  const auto sp = open.seeding();
  CHECK_THAT(sp.lo.x(), WithinRel(0.25 * d, 1e-12));
  CHECK_THAT(sp.hi.x() - sp.lo.x(), WithinRel(4.5 * d, 1e-12));  // 4.2.1: initial region 4.5d long
  CHECK_THAT(sp.hi.z() - sp.lo.z(), WithinRel(20 * d, 1e-12));
  CHECK_THAT(sp.hi.z(), WithinRel(59 * d, 1e-12));  // one diameter below the open top face
  SettlingColumnParams p;
  p.ends = ColumnEnds::closed;
  p.inner_walls = false;
  const SettlingColumn closed(p);
  CHECK(std::holds_alternative<cfd::NoSlipWall>(closed.boundary().at(2, 1)));
  CHECK(closed.walls().size() == 4);  // slot walls + ends
  CHECK(closed.dem_domain().periodic(0));
  CHECK_THAT(closed.seeding().hi.x() - closed.seeding().lo.x(), WithinRel(5 * d, 1e-12));
}

TEST_CASE("A settling column's fluid carries no net flux and returns to rest", "[geometry][column][cfd]") {
  // A short column (5d x W x 10d, d/W 0.8, 4 cells per d) with a disturbance w = w0 sin(pi y / W):
  // closed ends -> the projection leaves no net flux through any z plane; open ends (p = 0 at
  // both) -> no pressure difference drives it, the flux is the same through every plane and
  // decays by wall friction.
  SettlingColumnParams p;
  p.height_diameters = 10.0;
  p.region_height_diameters = 5.0;
  p.cells_per_diameter = 4;
  for (ColumnEnds ends : {ColumnEnds::closed, ColumnEnds::open}) {
    p.ends = ends;
    const SettlingColumn col(p);
    cfd::FlowParams fp;
    cfd::IncompressibleFlow flow(col.grid(), col.boundary(), rheology::Newtonian({1e-3}), fp);
    const double W = col.width(), w0 = 1e-3;
    flow.set_velocity([&](const Vec3& x) { return Vec3(0.0, 0.0, w0 * std::sin(pi * x.y() / W)); });
    const auto n = col.grid().cells();
    const auto flux = [&](Index k) {
      double s = 0.0;
      for (Index j = 0; j < n[1]; ++j)
        for (Index i = 0; i < n[0]; ++i) s += flow.velocity(2)(i, j, k);
      return s / static_cast<double>(n[0] * n[1]);
    };
    // Viscous decay time W^2 / (pi^2 nu) = 0.025 s: run 0.1 s.
    for (int s = 0; s < 100; ++s) flow.step(1e-3);
    double worst_spread = 0.0, top = flux(n[2] - 1);
    for (Index k = 1; k < n[2]; ++k) worst_spread = std::max(worst_spread, std::abs(flux(k) - top));
    INFO((ends == ColumnEnds::open ? "open" : "closed") << ": flux " << top << ", spread " << worst_spread);
    CHECK(worst_spread < 1e-12 * w0);  // incompressible: one flux through every plane
    if (ends == ColumnEnds::closed) CHECK(std::abs(top) < 1e-12 * w0);
    CHECK(std::abs(top) < 0.05 * w0 * 2 / pi);  // decayed below 5 % of the initial flux
    CHECK(max_abs(flow.velocity(2), n) < 0.05 * w0);
  }
}

TEST_CASE("Study geometries compose into ResolvedSolver and install their drive", "[geometry][solver]") {
  using SlotSolver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin,
                                    coupling::FictitiousDomain<coupling::WithRotation>, Slot>;
  using PowerLawSlotSolver =
      ResolvedSolver<rheology::PowerLaw, dem::HertzMindlin, coupling::DirectForcing<>, Slot>;
  using ColumnSolver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin,
                                      coupling::FictitiousDomain<coupling::WithRotation>, SettlingColumn>;
  using UniformSolver = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin,
                                       coupling::FictitiousDomain<coupling::WithoutRotation>, UniformFlow>;
  CHECK(SlotSolver::name() ==
        "ResolvedSolver<Newtonian, HertzMindlin, FictitiousDomain<WithRotation>, Slot>");
  CHECK(PowerLawSlotSolver::name().find(", Slot>") != std::string::npos);
  CHECK(ColumnSolver::name().find(", SettlingColumn>") != std::string::npos);
  CHECK(UniformSolver::name().find(", UniformFlow>") != std::string::npos);
  SlotParams gp;
  gp.diameter_over_width = 0.5;
  gp.length_diameters = 4.0;
  gp.height_diameters = 4.0;  // a periodic DEM axis must exceed 2 (2 r + skin) = 3 d
  gp.cells_per_diameter = 4;
  gp.slot_reynolds = 10.0;
  const Slot slot(gp);
  SlotSolver::Params sp;
  sp.flow.max_time_step = 1e-3;
  sp.dem.time_step = 2e-6;
  sp.dem.gravity = slot.gravity();
  dem::Material m;
  m.density = 2650.0;
  SlotSolver s(slot, rheology::Newtonian({1e-3}), {m}, sp);
  CHECK(s.dem().wall_count() == 2);
  Rng rng(1);
  for (const Vec3& x : dem::seed_random(slot.seeding(), rng)) {
    dem::ParticleSpec ps;
    ps.position = x;
    ps.radius = 2e-4;
    ps.velocity = Vec3(slot.modified_velocity(), 0.0, 0.0);
    s.add_particle(ps);
  }
  CHECK(s.particles().position.size() > 1);
  for (int k = 0; k < 3; ++k) s.step();
  // The mixture flux is held at U (particle interiors included, as the dissertation's inlet).
  CHECK_THAT(s.flow().bulk_velocity(0), WithinRel(slot.modified_velocity(), 1e-9));
  CHECK(s.flow().relative_divergence() < 1e-8);
}

TEST_CASE("Study geometries reject invalid parameters naming the parameter", "[geometry][errors]") {
  SlotParams p;
  p.diameter_over_width = 1.0;
  CHECK_THROWS_WITH(Slot(p), Contains("Slot: diameter_over_width = 1 is outside (0, 1)"));
  p = {};
  p.concentration = 0.64;
  CHECK_THROWS_WITH(Slot(p), Contains("concentration = 0.64 is outside [0, 0.63)"));
  p = {};
  p.length_diameters = 0.5;
  CHECK_THROWS_WITH(Slot(p), Contains("length_diameters = 0.5 is outside [1, 10000]"));
  p = {};
  p.leak_velocity = 1e-5;
  CHECK_THROWS_WITH(Slot(p), Contains("leak_velocity = 1e-05 is outside [0, 0] with inlet = periodic"));
  p.inlet = SlotInlet::inflow_outflow;
  p.leak_velocity = 1.0;  // more than all the fluid
  CHECK_THROWS_WITH(Slot(p), Contains("Slot: leak_velocity = 1 is outside [0, "));
  SettlingColumnParams c;
  c.region_height_diameters = 60.0;
  CHECK_THROWS_WITH(SettlingColumn(c), Contains("region_height_diameters = 60 is outside [1, 59]"));
  UniformFlowParams u;
  u.cells_per_diameter = 1;
  CHECK_THROWS_WITH(UniformFlow(u), Contains("cells_per_diameter = 1 is outside [2, 64]"));
}
