// Threads inside one run (FlowParams::threads): the OpenMP loops and FFTW's threads give the
// serial result to round-off, on the path the coupling will use (3D, masked, flow-rate control,
// power-law). This test binary is built with OpenMP (tests/CMakeLists.txt); without it the test
// fails instead of passing vacuously.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {
template <class Fluid, class Advection>
double threaded_difference(const Fluid& fluid, bool masked) {
  const MacGrid grid({16, 12, 8}, Vec3(1.6, 1.0, 0.8));
  BoxBoundary bc;
  bc.set_axis(1, NoSlipWall{});
  SolidMask mask;
  if (masked) mask = SolidMask(grid, [](const Vec3& x) { return (x - Vec3(0.8, 0.5, 0.4)).norm() - 0.25; });
  auto run = [&](int threads) {
    FlowParams p;
    p.density = 1.0;
    p.threads = threads;
    IncompressibleFlow<Fluid, NoTurbulence, Advection> flow(grid, bc, fluid, p, mask);
    flow.set_drive(FlowRateControl{0, 1.0});
    flow.set_velocity(
        [](const Vec3& x) { return Vec3(1.0, 0.1 * std::sin(4.0 * x[0]), 0.05 * std::cos(5.0 * x[1])); });
    for (int s = 0; s < 10; ++s) flow.step(0.01);
    return flow;
  };
  const auto serial = run(1);
  const auto threaded = run(2);
  double diff = 0.0;
  for (int c = 0; c < 3; ++c)
    for (Index q = 0; q < serial.velocity(c).storage_size(); ++q)
      diff = std::max(diff, std::abs(serial.velocity(c)[q] - threaded.velocity(c)[q]));
  for (Index k = 0; k < 8; ++k)
    for (Index j = 0; j < 12; ++j)
      for (Index i = 0; i < 16; ++i)
        diff = std::max(diff, std::abs(serial.pressure()(i, j, k) - threaded.pressure()(i, j, k)));
  return diff;
}
}  // namespace

TEST_CASE("Two threads give the serial result to round-off", "[cfd][threads]") {
  // Reference: the serial run. Velocity (u ~ 1) and pressure after 10 steps; round-off:
  // 1e-12 (the element-wise loops are bitwise; FFTW's threaded transforms may reorder sums).
  REQUIRE(openmp_available());
  const double newtonian =
      threaded_difference<rheology::Newtonian, CentralAdvection>(rheology::Newtonian({0.05}), false);
  const double masked =
      threaded_difference<rheology::Newtonian, CentralAdvection>(rheology::Newtonian({0.05}), true);
  const double tvd =
      threaded_difference<rheology::Newtonian, TvdAdvection<>>(rheology::Newtonian({0.05}), true);
  const double power =
      threaded_difference<rheology::PowerLaw, CentralAdvection>(rheology::PowerLaw({0.05, 0.5}), false);
  INFO("max difference: Newtonian " << newtonian << ", masked " << masked << ", TVD " << tvd << ", power law "
                                    << power);
  CHECK(newtonian <= 1e-12);
  CHECK(masked <= 1e-12);
  CHECK(tvd <= 1e-12);
  CHECK(power <= 1e-12);
}

TEST_CASE("A thread count outside [1, 256] is refused", "[cfd][threads]") {
  const MacGrid grid({8, 8, 1}, Vec3(1, 1, 0.125));
  FlowParams p;
  p.threads = 0;
  CHECK_THROWS_AS(IncompressibleFlow(grid, BoxBoundary{}, rheology::Newtonian({0.1}), p), InvalidParameter);
  p.threads = 1000;
  CHECK_THROWS_AS(IncompressibleFlow(grid, BoxBoundary{}, rheology::Newtonian({0.1}), p), InvalidParameter);
}
