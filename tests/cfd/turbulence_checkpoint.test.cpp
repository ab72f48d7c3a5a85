// Checkpoint of a turbulent flow: k and epsilon travel with the flow's save/load, so a KEpsilon
// or LaunderSharmaKEpsilon run saved halfway and resumed in a new process continues bitwise
// identically (as tests/cfd/checkpoint.test.cpp for laminar flows), and a checkpoint of other
// closure constants is refused.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
namespace fs = std::filesystem;

// A 3D slot, walls on y, periodic x and z, a masked cylinder across z, flow-rate control: the
// wall function at box walls and at solid cells ("kepsilon"), the low-Re wall values
// ("launder_sharma"), k and eps started from a non-uniform state.
template <class Model, class Run>
void turbulent_case(Model model, Run&& run) {
  const MacGrid grid({8, 12, 4}, Vec3(2.0, 2.0, 1.0));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  SolidMask mask(grid, [](const Vec3& x) { return std::hypot(x[0] - 1.0, x[1] - 1.0) - 0.3; });
  FlowParams p;
  p.density = 1.0;
  IncompressibleFlow<rheology::Newtonian, Model> flow(grid, bc, rheology::Newtonian({1e-3}), p, mask,
                                                      std::move(model));
  flow.set_drive(FlowRateControl{0, 1.0});
  flow.set_velocity([](const Vec3& x) { return Vec3(x[1] * (2.0 - x[1]), 0.0, 0.01 * x[0]); });
  flow.turbulence().set_state([](const Vec3& x) {
    return KEpsilonValue{1e-2 * (1.0 + x[1]), 1e-2 * (1.0 + 0.5 * x[0])};
  });
  run(flow);
}

template <class Run>
void with_model(const std::string& name, Run&& run) {
  if (name == "kepsilon")
    turbulent_case(KEpsilon(), run);
  else
    turbulent_case(LaunderSharmaKEpsilon(), run);
}

std::string slurp(const fs::path& f) {
  std::ifstream is(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
}

constexpr int first_half = 6, second_half = 8;
constexpr double dt = 0.02;

fs::path dir() { return fs::path(PROPPANT_TEST_OUTPUT_DIR) / "cfd_turbulence_checkpoint"; }
}  // namespace

TEST_CASE("turbulent checkpoint: resume in this process (helper, run by the restart test)",
          "[.cfd-turbulence-resume]") {
  const char* name = std::getenv("PROPPANT_TURBULENCE_RESUME_CASE");
  REQUIRE(name != nullptr);
  with_model(name, [&](auto& flow) {
    flow.load(dir() / (std::string(name) + "_half.chk"));
    for (int s = 0; s < second_half; ++s) flow.step(dt);
    flow.save(dir() / (std::string(name) + "_resumed.chk"));
  });
}

TEST_CASE("A k-epsilon flow resumed from a checkpoint in a new process continues bitwise identically",
          "[cfd][checkpoint][turbulence]") {
  fs::create_directories(dir());
  for (const std::string name : {"kepsilon", "launder_sharma"}) {
    INFO("model " << name);
    double k_straight = 0.0;
    with_model(name, [&](auto& flow) {
      for (int s = 0; s < first_half; ++s) flow.step(dt);
      flow.save(dir() / (name + "_half.chk"));
      for (int s = 0; s < second_half; ++s) flow.step(dt);
      flow.save(dir() / (name + "_straight.chk"));
      k_straight = flow.turbulence().kinetic_energy(3, 2, 1);
    });
    fs::remove(dir() / (name + "_resumed.chk"));
    const std::string cmd = "PROPPANT_TURBULENCE_RESUME_CASE=" + name + " " +
                            fs::read_symlink("/proc/self/exe").string() + " '[.cfd-turbulence-resume]' > " +
                            (dir() / (name + "_resume.log")).string() + " 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const std::string straight = slurp(dir() / (name + "_straight.chk"));
    REQUIRE(!straight.empty());
    CHECK(slurp(dir() / (name + "_resumed.chk")) == straight);
    // k itself came back (not only the velocity): loading restores it exactly, and a run that
    // skipped the load would differ (the comparison can fail).
    with_model(name, [&](auto& flow) {
      flow.load(dir() / (name + "_straight.chk"));
      CHECK(flow.turbulence().kinetic_energy(3, 2, 1) == k_straight);
      flow.load(dir() / (name + "_half.chk"));
      for (int s = 0; s < second_half - 1; ++s) flow.step(dt);
      flow.save(dir() / (name + "_short.chk"));
    });
    CHECK(slurp(dir() / (name + "_short.chk")) != straight);
  }
}

TEST_CASE("A k-epsilon checkpoint with other closure constants or another closure is refused",
          "[cfd][checkpoint][turbulence]") {
  fs::create_directories(dir());
  const fs::path file = dir() / "constants.chk";
  turbulent_case(KEpsilon(), [&](auto& flow) {
    flow.step(dt);
    flow.save(file);
  });
  KEpsilon::Params other;
  other.c1 = 1.5;
  turbulent_case(KEpsilon(other), [&](auto& flow) { CHECK_THROWS_AS(flow.load(file), IoError); });
  turbulent_case(LaunderSharmaKEpsilon(), [&](auto& flow) { CHECK_THROWS_AS(flow.load(file), IoError); });
  turbulent_case(KEpsilon(), [&](auto& flow) { CHECK_NOTHROW(flow.load(file)); });
}
