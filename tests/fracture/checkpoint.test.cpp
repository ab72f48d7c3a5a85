// Checkpoint/restart of the whole planar-fracture state (io/checkpoint.hpp byte format): a run
// resumed from a checkpoint in a freshly built simulator continues bit for bit as the
// uninterrupted run, across a re-meshing; other parameters are refused.
#include <catch2/catch.hpp>

#include <filesystem>

#include "proppant/fracture/checkpoint.hpp"
#include "proppant/fracture/initial_state.hpp"
#include "proppant/fracture/output.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {
PlanarFracture make(double viscosity = 1.1e-3) {
  Solid solid;
  Fluid fluid;
  fluid.consistency = viscosity;
  Injection inj;
  SimulationControls ctl;
  ctl.step.front = FrontAdvance::explicit_front;
  ctl.step.asymptote = TipAsymptote::viscosity;
  const Mesh mesh = Mesh::centred(21, 21, 0.3, 0.3);
  return PlanarFracture(solid, fluid, inj, ctl,
                        radial_start(mesh, solid, fluid, inj, RadialVertex::viscosity, 0.12));
}
}  // namespace

TEST_CASE("A planar fracture resumed from a checkpoint continues bit for bit", "[fracture][checkpoint]") {
  const std::filesystem::path file =
      std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "fracture_checkpoint.bin";
  PlanarFracture straight = make();
  straight.advance_to(0.02);
  save_checkpoint(file, straight);
  straight.advance_to(0.2);  // re-meshes on the way
  REQUIRE(straight.state().remeshings >= 1);

  PlanarFracture resumed = make();
  load_checkpoint(file, resumed);
  CHECK(resumed.state().time == 0.02);
  resumed.advance_to(0.2);
  const FractureState &a = straight.state(), &b = resumed.state();
  CHECK(a.time == b.time);
  CHECK(a.mesh.same_as(b.mesh));
  CHECK(a.w == b.w);
  CHECK(a.p == b.p);
  CHECK(a.phi == b.phi);
  CHECK(a.footprint.channel == b.footprint.channel);
  CHECK(a.injected_volume == b.injected_volume);
  CHECK(straight.statistics().steps == resumed.statistics().steps);

  // A simulator with another fluid refuses the file, naming it.
  PlanarFracture other = make(2e-3);
  CHECK_THROWS_WITH(load_checkpoint(file, other),
                    Catch::Contains("other parameters") && Catch::Contains(file.string()));
  // A truncated file is refused.
  const auto size = std::filesystem::file_size(file);
  std::filesystem::resize_file(file, size / 2);
  CHECK_THROWS_AS(load_checkpoint(file, resumed), IoError);
}

TEST_CASE("VTK snapshots of the fracture plane carry width and pressure on an image grid",
          "[fracture][output]") {
  PlanarFracture sim = make();
  sim.advance_to(0.005);
  const std::filesystem::path file =
      std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "fracture_snapshot.vti";
  write_fracture_vtk(file, sim.state(), sim.sigma());
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("WholeExtent=\"0 21 0 21 0 1\"") != std::string::npos);
  CHECK(text.find("Name=\"width\"") != std::string::npos);
  CHECK(text.find("Name=\"net_pressure\"") != std::string::npos);
  // ETA: half-way in log time after half the wall time leaves as much again.
  Progress p(1.0, 100.0, 0.0, nullptr);
  CHECK(p.fraction(10.0) == Approx(0.5));
  CHECK(p.fraction(1.0) == 0.0);
}
