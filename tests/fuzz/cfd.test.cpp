// Fuzz: invalid flow-engine parameter sets (FlowParams, the periodic drives, the face conditions,
// the grid, the slot inflows, the FFT solver) are rejected with a proppant::Error naming the
// parameter (tests/fuzz/param_fuzz.hpp: >= 1000 random invalid sets each).
#include <array>
#include <limits>

#include "param_fuzz.hpp"
#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant;
using namespace proppant::cfd;

namespace {
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_v = std::numeric_limits<double>::infinity();

const MacGrid& small_grid() {
  static const MacGrid g({4, 4, 4}, Vec3(1, 1, 1));
  return g;
}
BoxBoundary slot_box() {
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  return bc;
}
}  // namespace

TEST_CASE("Fuzz: invalid FlowParams are rejected, naming the parameter", "[fuzz][cfd]") {
  ParamFuzz<FlowParams> fuzz("FlowParams", {});
  fuzz.positive("density", &FlowParams::density)
      .positive("cfl_limit", &FlowParams::cfl_limit)
      .in_range("cfl", &FlowParams::cfl, 0.0, 1.0)
      .invalid_values("cfl", &FlowParams::cfl, {0.0})
      .invalid_values("max_time_step", &FlowParams::max_time_step, {0.0, -1.0, -inf_v, nan_v})
      .positive("momentum_tolerance", &FlowParams::momentum_tolerance)
      .positive("momentum_max_iterations", &FlowParams::momentum_max_iterations)
      .positive("pressure_tolerance", &FlowParams::pressure_tolerance)
      .positive("pressure_max_iterations", &FlowParams::pressure_max_iterations)
      .positive("immersed_viscous_limit", &FlowParams::immersed_viscous_limit)
      .in_range("threads", &FlowParams::threads, 1, 256);
  fuzz.run([](const FlowParams& p) {
    (void)IncompressibleFlow(small_grid(), slot_box(), rheology::Newtonian{}, p);
  });
}

TEST_CASE("Fuzz: invalid flow-rate controllers are rejected, naming the parameter", "[fuzz][cfd][drive]") {
  ParamFuzz<FlowRateControl> fuzz("FlowRateControl", {0, 0.1});
  fuzz.in_range("FlowRateControl.axis", &FlowRateControl::axis, 0, 2)
      .invalid_values("FlowRateControl.axis", &FlowRateControl::axis, {1})  // walls normal to y
      .invalid_values("FlowRateControl.bulk_velocity", &FlowRateControl::bulk_velocity,
                      {nan_v, inf_v, -inf_v});
  IncompressibleFlow flow(small_grid(), slot_box(), rheology::Newtonian{});
  fuzz.run([&](const FlowRateControl& p) { flow.set_drive(p); });
}

namespace {
struct GradientParams {
  double gx = 1.0, gy = 0.0, gz = 0.0;  ///< -d<p>/dx_i [Pa/m]
};
}  // namespace

TEST_CASE("Fuzz: invalid mean pressure gradients are rejected, naming the component", "[fuzz][cfd][drive]") {
  ParamFuzz<GradientParams> fuzz("MeanPressureGradient", {});
  const std::vector<double> bad{nan_v, inf_v, -inf_v};
  fuzz.invalid_values("MeanPressureGradient.gradient[0]", &GradientParams::gx, bad)
      .invalid_values("MeanPressureGradient.gradient[1]", &GradientParams::gy, bad)
      .invalid_values("MeanPressureGradient.gradient[2]", &GradientParams::gz, bad);
  IncompressibleFlow flow(small_grid(), slot_box(), rheology::Newtonian{});
  fuzz.run([&](const GradientParams& g) { flow.set_drive(MeanPressureGradient{Vec3(g.gx, g.gy, g.gz)}); });
}

namespace {
// The face conditions with a value: a porous slot with an outlet, a pressure-driven channel with
// a moving wall on z.
struct FaceParams {
  double leak_velocity = 0.01;                      ///< PorousWall on y [m/s]
  double pressure = 2.0;                            ///< ConstantPressure on x_low [Pa]
  double wall_x = 1.0, wall_y = 0.5, wall_z = 0.0;  ///< MovingWall on z_high [m/s]
};
}  // namespace

TEST_CASE("Fuzz: invalid face conditions are rejected, naming the condition and its value",
          "[fuzz][cfd][bc]") {
  ParamFuzz<FaceParams> fuzz("BoxBoundary", {});
  const std::vector<double> bad{nan_v, inf_v, -inf_v};
  fuzz.invalid_values("PorousWall.leak_velocity", &FaceParams::leak_velocity, bad)
      .invalid_values("ConstantPressure.pressure", &FaceParams::pressure, bad)
      .invalid_values("MovingWall.velocity[0]", &FaceParams::wall_x, bad)
      .invalid_values("MovingWall.velocity[1]", &FaceParams::wall_y, bad)
      .invalid_values("MovingWall.velocity[2]", &FaceParams::wall_z, {nan_v, inf_v, 1.0, -1e-3});
  fuzz.run([](const FaceParams& f) {
    BoxBoundary bc;
    bc.set(Face::x_low, ConstantPressure{f.pressure})
        .set(Face::x_high, Outflow{})
        .set_axis(1, PorousWall{f.leak_velocity})
        .set(Face::z_low, NoSlipWall{})
        .set(Face::z_high, MovingWall{Vec3(f.wall_x, f.wall_y, f.wall_z)});
    (void)IncompressibleFlow(small_grid(), bc, rheology::Newtonian{});
  });
}

namespace {
struct GridParams {
  Index cells_x = 4, cells_y = 3, cells_z = 2;
  double length_x = 1.0, length_y = 0.5, length_z = 0.25;  ///< [m]
  double origin_x = 0.0, origin_y = -1.0, origin_z = 2.0;  ///< [m]
};
}  // namespace

TEST_CASE("Fuzz: invalid MAC grids are rejected, naming the parameter", "[fuzz][cfd][grid]") {
  ParamFuzz<GridParams> fuzz("MacGrid", {});
  const std::vector<double> bad{nan_v, inf_v, -inf_v};
  fuzz.positive("cells_x", &GridParams::cells_x)
      .positive("cells_y", &GridParams::cells_y)
      .positive("cells_z", &GridParams::cells_z)
      .positive("length_x", &GridParams::length_x)
      .positive("length_y", &GridParams::length_y)
      .positive("length_z", &GridParams::length_z)
      .invalid_values("origin_x", &GridParams::origin_x, bad)
      .invalid_values("origin_y", &GridParams::origin_y, bad)
      .invalid_values("origin_z", &GridParams::origin_z, bad);
  fuzz.run([](const GridParams& g) {
    (void)MacGrid({g.cells_x, g.cells_y, g.cells_z}, Vec3(g.length_x, g.length_y, g.length_z),
                  Vec3(g.origin_x, g.origin_y, g.origin_z));
  });
}

TEST_CASE("Fuzz: invalid slot inflows are rejected, naming the parameter", "[fuzz][cfd][inflow]") {
  ParamFuzz<SlotInflow> fuzz("SlotInflow", {});
  fuzz.non_negative("mean_velocity", &SlotInflow::mean_velocity)
      .positive("slot_width", &SlotInflow::slot_width)
      .invalid_values("wall_position", &SlotInflow::wall_position, {nan_v, inf_v, -inf_v})
      .in_range("wall_axis", &SlotInflow::wall_axis, 0, 2)
      .in_range("flow_axis", &SlotInflow::flow_axis, 0, 2)
      .invalid_values("flow_axis", &SlotInflow::flow_axis, {1})  // the wall axis
      .invalid_values("flow_sign", &SlotInflow::flow_sign, {0.0, 0.5, -2.0, nan_v, inf_v})
      .positive("flow_index", &SlotInflow::flow_index)
      .in_range("branch_fraction", &SlotInflow::branch_fraction, 0.0, 1.0);
  fuzz.run([](const SlotInflow& s) { (void)power_law_slot_inflow(s); });
}

TEST_CASE("Fuzz: invalid turbulent slot inflows are rejected, naming the parameter", "[fuzz][cfd][inflow]") {
  SlotInflow valid;
  valid.slot_width = 0.02;
  valid.mean_velocity = 1.0;
  ParamFuzz<SlotInflow> fuzz("SlotInflow (turbulent)", valid);
  fuzz.positive("mean_velocity", &SlotInflow::mean_velocity)
      .positive("slot_width", &SlotInflow::slot_width)
      .invalid_values("wall_position", &SlotInflow::wall_position, {nan_v, inf_v, -inf_v})
      .in_range("wall_axis", &SlotInflow::wall_axis, 0, 2)
      .in_range("flow_axis", &SlotInflow::flow_axis, 0, 2)
      .invalid_values("flow_sign", &SlotInflow::flow_sign, {0.0, 3.0, nan_v, -inf_v})
      .invalid_values("flow_index", &SlotInflow::flow_index, {0.5, 2.0, 0.0, nan_v})
      .in_range("branch_fraction", &SlotInflow::branch_fraction, 0.0, 1.0)
      .invalid_values("branch_fraction", &SlotInflow::branch_fraction, {1.0});
  fuzz.run([](const SlotInflow& s) { (void)turbulent_slot_inflow(s, 1e-6); });
}

namespace {
struct PoissonParams {
  Index cells_x = 4, cells_y = 3, cells_z = 2;
  double spacing_x = 0.1, spacing_y = 0.2, spacing_z = 0.3;  ///< [m]
};
}  // namespace

TEST_CASE("Fuzz: invalid FFT Poisson solvers are rejected, naming the parameter", "[fuzz][cfd][poisson]") {
  ParamFuzz<PoissonParams> fuzz("FftPoissonSolver", {});
  fuzz.positive("cells", &PoissonParams::cells_x)
      .positive("cells", &PoissonParams::cells_y)
      .positive("cells", &PoissonParams::cells_z)
      .positive("spacing", &PoissonParams::spacing_x)
      .positive("spacing", &PoissonParams::spacing_y)
      .positive("spacing", &PoissonParams::spacing_z);
  fuzz.run([](const PoissonParams& p) {
    (void)FftPoissonSolver(
        {p.cells_x, p.cells_y, p.cells_z}, {p.spacing_x, p.spacing_y, p.spacing_z},
        {PoissonAxis::periodic, PoissonAxis::neumann_dirichlet, PoissonAxis::dirichlet_dirichlet});
  });
}
