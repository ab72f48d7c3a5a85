// A velocity prescribed on faces inside the implicit momentum solve (prescribed_velocity.hpp):
// the hook of the fictitious-domain coupling, tested on flows with a closed-form answer.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;
using Catch::Matchers::WithinRel;

TEST_CASE("Prescribed bands drive plane Couette flow: linear profile and shear impulse exact",
          "[cfd][prescribed]") {
  // Fully periodic 4 x 32 box; u = U prescribed (weight 1) on the u faces of rows 0-3 and u = 0 on
  // rows 16-19, v = 0 on both bands. Steady state: u linear between the band faces' centres
  // (gap 13 h on each side), exact on the grid (the stencil is exact for linear profiles);
  // the moving band gives the fluid 2 mu U / (13 h) per unit area and time. mu = rho = 1, U = 1.
  const Index nx = 4, ny = 32;
  const double h = 1.0 / ny, mu = 1.0, u_band = 1.0, dt = 0.01;
  const MacGrid grid({nx, ny, 1}, Vec3(nx * h, 1.0, h));
  BoxBoundary bc;  // periodic
  FlowParams p;
  p.density = 1.0;
  p.momentum_tolerance = 1e-12;
  IncompressibleFlow flow(grid, bc, rheology::Newtonian({mu}), p);
  PrescribedVelocity pv;
  for (Index j = 0; j < ny; ++j) {
    const bool moving = j <= 3, still = j >= 16 && j <= 19;
    if (!moving && !still) continue;
    for (Index i = 0; i < nx; ++i) {
      pv.add(0, flow.velocity(0).linear(i, j, 0), 1.0, moving ? u_band : 0.0);
      pv.add(1, flow.velocity(1).linear(i, j, 0), 1.0, 0.0);
    }
  }
  flow.set_prescribed_velocity(pv);
  for (int s = 0; s < 400; ++s) flow.step(dt);  // (13 h)^2 / nu = 0.165: steady to 1e-12
  double err = 0.0;
  for (Index j = 4; j < 16; ++j)
    for (Index i = 0; i < nx; ++i) {
      const double exact = u_band * (16.0 - static_cast<double>(j)) / 13.0;  // from row 3 to row 16
      err = std::max(err, std::abs(flow.velocity(0)(i, j, 0) - exact));
    }
  double impulse = 0.0;  // on the moving band, per step
  const auto& imp = flow.prescribed_impulse(0);
  for (std::size_t e = 0; e < imp.size(); ++e)
    if (pv.entries[0][e].velocity > 0.0) impulse += imp[e];
  const double area = nx * h * h;  // x-z face of the box
  const double shear = 2.0 * mu * u_band / (13.0 * h) * area * dt;
  INFO("max error of the linear profile " << err << "; impulse " << impulse << " against " << shear);
  CHECK(err <= 1e-10);
  CHECK_THAT(impulse, WithinRel(shear, 1e-8));
  CHECK(flow.relative_divergence() <= 1e-12);
}

TEST_CASE("Prescribed-velocity entries are validated", "[cfd][prescribed]") {
  PrescribedVelocity pv;
  CHECK_THROWS_AS(pv.add(3, 0, 0.5, 0.0), InvalidParameter);
  CHECK_THROWS_AS(pv.add(0, 0, 0.0, 0.0), InvalidParameter);
  CHECK_THROWS_AS(pv.add(0, 0, 1.5, 0.0), InvalidParameter);
  CHECK_THROWS_AS(pv.add(0, 0, 0.5, std::nan("")), InvalidParameter);
  const MacGrid grid({4, 4, 4}, Vec3(1, 1, 1));
  IncompressibleFlow flow(grid, BoxBoundary{}, rheology::Newtonian({1.0}), FlowParams{});
  pv.add(0, -1, 0.5, 0.0);
  CHECK_THROWS_AS(flow.set_prescribed_velocity(pv), InvalidParameter);
}
