// Fuzz: invalid geometry parameter sets (the study geometries Slot, UniformFlow,
// SettlingColumn) are rejected with a proppant::Error naming the parameter.
#include "proppant/geometry.hpp"
#include "param_fuzz.hpp"

using proppant::testing::ParamFuzz;
using namespace proppant;
using namespace proppant::geometry;

namespace {
// Small valid sets, so that building the grid costs nothing.
SlotParams small_slot() {
  SlotParams p;
  p.cells_per_diameter = 2;
  p.inlet = SlotInlet::inflow_outflow;  // leak and inset are checked in this arrangement
  return p;
}
}  // namespace

TEST_CASE("Fuzz: invalid Slot parameters are rejected, naming the parameter", "[fuzz][geometry]") {
  ParamFuzz<SlotParams> fuzz("Slot", small_slot());
  fuzz.positive("particle_diameter", &SlotParams::particle_diameter)
      .in_range("diameter_over_width", &SlotParams::diameter_over_width, 0.0, 1.0)
      .invalid_values("diameter_over_width", &SlotParams::diameter_over_width, {0.0, 1.0})
      .in_range("length_diameters", &SlotParams::length_diameters, 1.0, 1e4)
      .in_range("height_diameters", &SlotParams::height_diameters, 1.0, 1e4)
      .in_range("cells_per_diameter", &SlotParams::cells_per_diameter, 2, 64)
      .in_range("concentration", &SlotParams::concentration, 0.0, random_close_packing)
      .invalid_values("concentration", &SlotParams::concentration, {random_close_packing})
      .positive("fluid_density", &SlotParams::fluid_density)
      .positive("consistency", &SlotParams::consistency)
      .in_range("flow_index", &SlotParams::flow_index, 0.0, 2.0)
      .invalid_values("flow_index", &SlotParams::flow_index, {0.0, 2.0})
      .in_range("slot_reynolds", &SlotParams::slot_reynolds, 0.0, 1e6)
      .non_negative("leak_velocity", &SlotParams::leak_velocity)
      .invalid_values("leak_velocity", &SlotParams::leak_velocity, {1.0, 1e3})  // more than all the fluid
      .in_range("dem_inset_diameters", &SlotParams::dem_inset_diameters, 0.0, 4.0);
  fuzz.run([](const SlotParams& p) { (void)Slot(p); });
}

TEST_CASE("Fuzz: invalid UniformFlow parameters are rejected, naming the parameter", "[fuzz][geometry]") {
  UniformFlowParams valid;
  valid.cells_per_diameter = 2;
  ParamFuzz<UniformFlowParams> fuzz("UniformFlow", valid);
  fuzz.positive("particle_diameter", &UniformFlowParams::particle_diameter)
      .in_range("length_diameters", &UniformFlowParams::length_diameters, 1.0, 1e4)
      .in_range("width_diameters", &UniformFlowParams::width_diameters, 1.0, 1e4)
      .in_range("height_diameters", &UniformFlowParams::height_diameters, 1.0, 1e4)
      .in_range("cells_per_diameter", &UniformFlowParams::cells_per_diameter, 2, 64)
      .in_range("concentration", &UniformFlowParams::concentration, 0.0, random_close_packing)
      .invalid_values("concentration", &UniformFlowParams::concentration, {random_close_packing})
      .positive("fluid_density", &UniformFlowParams::fluid_density)
      .positive("viscosity", &UniformFlowParams::viscosity)
      .in_range("particle_reynolds", &UniformFlowParams::particle_reynolds, 0.0, 1e6);
  fuzz.run([](const UniformFlowParams& p) { (void)UniformFlow(p); });
}

TEST_CASE("Fuzz: invalid SettlingColumn parameters are rejected, naming the parameter", "[fuzz][geometry]") {
  SettlingColumnParams valid;
  valid.cells_per_diameter = 2;
  ParamFuzz<SettlingColumnParams> fuzz("SettlingColumn", valid);
  fuzz.positive("particle_diameter", &SettlingColumnParams::particle_diameter)
      .in_range("diameter_over_width", &SettlingColumnParams::diameter_over_width, 0.0, 1.0)
      .invalid_values("diameter_over_width", &SettlingColumnParams::diameter_over_width, {0.0, 1.0})
      .in_range("length_diameters", &SettlingColumnParams::length_diameters, 1.0, 1e4)
      .in_range("height_diameters", &SettlingColumnParams::height_diameters, 1.0, 1e4)
      .in_range("region_height_diameters", &SettlingColumnParams::region_height_diameters, 1.0, 59.0)
      .in_range("cells_per_diameter", &SettlingColumnParams::cells_per_diameter, 2, 64)
      .in_range("concentration", &SettlingColumnParams::concentration, 0.0, random_close_packing)
      .invalid_values("concentration", &SettlingColumnParams::concentration, {random_close_packing})
      .positive("fluid_density", &SettlingColumnParams::fluid_density)
      .positive("viscosity", &SettlingColumnParams::viscosity)
      .in_range("inner_wall_inset_diameters", &SettlingColumnParams::inner_wall_inset_diameters, 0.0, 2.0);
  fuzz.run([](const SettlingColumnParams& p) { (void)SettlingColumn(p); });
}
