// The VelocityOutlet face (prescribed normal velocity, zero-gradient tangential velocity) against
// the Inflow face used as an outlet: a vortex convected out of a 3D box.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/cfd.hpp"
#include "proppant/rheology.hpp"

using namespace proppant;
using namespace proppant::cfd;

namespace {

enum class Variant { periodic_newtonian, masked_exact, masked_immersed, masked_power_law };

const char* variant_name(Variant v) {
  switch (v) {
    case Variant::periodic_newtonian: return "3D, y and z periodic, Newtonian, unmasked";
    case Variant::masked_exact: return "3D, wall + masked wall in y, exact solid treatment";
    case Variant::masked_immersed: return "3D, wall + masked wall in y, immersed solid treatment";
    case Variant::masked_power_law: return "3D, wall + masked wall in y, power law n 0.5, immersed";
  }
  return "";
}

struct OutletRun {
  double initial_energy = 0.0;          // of the disturbance at t = 0 [m^5/s^2]
  std::vector<double> energy;           // of (u - u_base) every `every` steps (disturbance_left)
  double flux_error = 0.0;              // max over steps |Q(x_high) - Q_prescribed| / Q_prescribed
  double divergence = 0.0;              // relative divergence at t_end
  double peak_tangential = 0.0;         // max over steps of max |u_y|, |u_z| in the last cell column
  std::vector<VelocityField> snapshot;  // u every `every` steps
};

const Index nx = 32, ny = 16, nz = 16;
const double h = 1.0 / 16.0, t_end = 1.4;
const int steps = 100, every = 10;

// 1/2 sum |a - b|^2 dV over the stored faces (each once: periodic duplicates left out).
double difference_energy(const VelocityField& a, const VelocityField& b, bool y_periodic) {
  double e = 0.0;
  for (int c = 0; c < 3; ++c)
    for (Index k = 0; k < nz; ++k)
      for (Index j = 0; j < ny + (c == 1 && !y_periodic ? 1 : 0); ++j)
        for (Index i = 0; i < nx + (c == 0 ? 1 : 0); ++i) {
          const double d = a[c](i, j, k) - b[c](i, j, k);
          e += 0.5 * d * d * h * h * h;
        }
  return e;
}

// Box 2 x 1 x 1 (32 x 16 x 16 cells), U = 1 along x from x_low, out through x_high (Inflow or
// VelocityOutlet with the same velocity function), z periodic. periodic_newtonian: y periodic and
// the uniform profile; the masked variants: a no-slip wall at y = 0 and solid cells above
// y = 13 h (as at the branched slot's outlet 1, the solid meets the outlet face), Poiseuille
// profile across the 13 fluid cells. The disturbance (vortex): a streamwise vortex blob, psi =
// A exp(-r^2 / sigma^2) about (x0, yc, zc) = (1.2, w / 2, 0.5), sigma 0.15, u_y = -d psi / dz,
// u_z = d psi / dy (peak swirl 0.3 U), projected. Its centre reaches the outlet at t = 0.8 s,
// its 3 sigma edge at 1.25 s; run to t_end = 1.4 s with 100 fixed steps (Courant <= 0.45).
// nu ~ 0.004 m^2/s: cell Reynolds number U h / nu = 16 (the branched slot's is 22).
template <class Fluid>
OutletRun run(Variant v, bool velocity_outlet, bool vortex, const Fluid& fluid) {
  const double U = 1.0;
  const MacGrid grid({nx, ny, nz}, Vec3(nx * h, ny * h, nz * h));
  const bool masked = v != Variant::periodic_newtonian;
  const double w = masked ? 13.0 * h : ny * h;  // the fluid width
  auto profile = [=](const Vec3& x, double) {
    if (!masked) return Vec3(U, 0.0, 0.0);
    const double s = x[1];
    return Vec3(s > 0.0 && s < w ? 6.0 * U * s * (w - s) / (w * w) : 0.0, 0.0, 0.0);
  };
  BoxBoundary bc;
  bc.set(Face::x_low, Inflow{profile});
  if (velocity_outlet)
    bc.set(Face::x_high, VelocityOutlet{profile});
  else
    bc.set(Face::x_high, Inflow{profile});
  if (masked) bc.set_axis(1, NoSlipWall{});
  FlowParams p;
  p.density = 1.0;
  p.solid_treatment = v == Variant::masked_exact ? SolidTreatment::exact : SolidTreatment::immersed;
  SolidMask mask;
  if (masked) mask = SolidMask(grid, [w](const Vec3& x) { return w - x[1]; });
  IncompressibleFlow flow(grid, bc, fluid, p, mask);
  const double x0 = 1.2, yc = 0.5 * w, zc = 0.5, sigma = 0.15;
  const double amp = vortex ? 0.3 * U * sigma * std::exp(0.5) / std::sqrt(2.0) : 0.0;
  flow.set_velocity([&](const Vec3& x) {
    Vec3 u = profile(x, 0.0);
    const double dy = x[1] - yc, dz = x[2] - zc, dx = x[0] - x0;
    const double e = amp * std::exp(-(dx * dx + dy * dy + dz * dz) / (sigma * sigma));
    u[1] += 2.0 * dz / (sigma * sigma) * e;
    u[2] += -2.0 * dy / (sigma * sigma) * e;
    return u;
  });
  flow.project(1.0);
  // The outlet flux, from the face velocities or prescribed (the velocity function summed over
  // the faces of the fluid cells).
  auto outlet_flux = [&](bool prescribed) {
    double q = 0.0;
    for (Index k = 0; k < nz; ++k)
      for (Index j = 0; j < ny; ++j) {
        if (flow.solid_mask().any() && flow.solid_mask().solid(nx - 1, j, k)) continue;
        q += (prescribed ? profile(grid.face_centre(0, nx, j, k), flow.time())[0]
                         : flow.velocity(0)(nx, j, k)) *
             h * h;
      }
    return q;
  };
  OutletRun r;
  auto fields = [&] { return VelocityField{flow.velocity(0), flow.velocity(1), flow.velocity(2)}; };
  // The disturbance at t = 0: u minus the profile.
  VelocityField base = fields();
  for (int c = 0; c < 3; ++c) base[c].fill(0.0);
  for (Index k = 0; k < nz; ++k)
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i <= nx; ++i) base[0](i, j, k) = profile(grid.face_centre(0, i, j, k), 0.0)[0];
  r.initial_energy = difference_energy(fields(), base, !masked);
  for (int s = 1; s <= steps; ++s) {
    flow.step(t_end / steps);
    const double q = outlet_flux(true);
    r.flux_error = std::max(r.flux_error, std::abs(outlet_flux(false) - q) / q);
    for (Index k = 0; k < nz; ++k)
      for (Index j = 0; j < ny; ++j)
        r.peak_tangential = std::max({r.peak_tangential, std::abs(flow.velocity(1)(nx - 1, j, k)),
                                      std::abs(flow.velocity(2)(nx - 1, j, k))});
    if (s % every == 0) r.snapshot.push_back(fields());
  }
  r.divergence = flow.relative_divergence();
  return r;
}

// The disturbance's energy over time: u of the run with the vortex minus u of the same
// configuration without it (the base run differs from the profile by the discrete steady state
// and its transient).
template <class Fluid>
OutletRun disturbance_left(Variant v, bool velocity_outlet, const Fluid& fluid) {
  OutletRun with = run(v, velocity_outlet, true, fluid);
  const OutletRun base = run(v, velocity_outlet, false, fluid);
  for (std::size_t m = 0; m < with.snapshot.size(); ++m)
    with.energy.push_back(
        difference_energy(with.snapshot[m], base.snapshot[m], v == Variant::periodic_newtonian));
  with.peak_tangential -= base.peak_tangential;
  return with;
}

}  // namespace

TEST_CASE(
    "A vortex convected out of a 3D box leaves through a VelocityOutlet face and is reflected "
    "by an Inflow face, and the outlet flux is the prescribed one to round-off",
    "[cfd][outlet][3d]") {
  // What is measured: the disturbance energy left in the box at t_end = 1.4 s (the vortex's
  // 3 sigma edge passed the outlet at 1.25 s) with each outlet kind, and their ratio. Inflow as
  // the outlet holds u_y = u_z = 0 on the face: the swirl piles up in the last cell columns
  // (the branched slot's outlet artefact, docs/performance.md) and part of it stays.
  const Variant v = GENERATE(Variant::periodic_newtonian, Variant::masked_exact, Variant::masked_immersed,
                             Variant::masked_power_law);
  OutletRun outlet, inflow;
  if (v == Variant::masked_power_law) {
    // n 0.5, K such that the viscosity at the mean wall shear rate 6 U / w = 7.4 1/s is 0.004 Pa s.
    const rheology::PowerLaw fluid({0.011, 0.5, 1e-3});
    outlet = disturbance_left(v, true, fluid);
    inflow = disturbance_left(v, false, fluid);
  } else {
    const rheology::Newtonian fluid({0.004});
    outlet = disturbance_left(v, true, fluid);
    inflow = disturbance_left(v, false, fluid);
  }
  std::ostringstream series;
  for (std::size_t m = 0; m < outlet.energy.size(); ++m)
    series << " t " << (m + 1) * every * t_end / steps << ": " << outlet.energy[m] / outlet.initial_energy
           << " / " << inflow.energy[m] / inflow.initial_energy << ";";
  const double left_outlet = outlet.energy.back() / outlet.initial_energy;
  const double left_inflow = inflow.energy.back() / inflow.initial_energy;
  const double ratio = left_outlet / left_inflow;
  INFO(variant_name(v) << ": disturbance energy / initial, VelocityOutlet / Inflow:" << series.str()
                       << " ratio at t_end " << ratio << "; peak max |u_t| in the last column "
                       << outlet.peak_tangential << " / " << inflow.peak_tangential
                       << " m/s; outlet flux error " << outlet.flux_error << "; relative divergence "
                       << outlet.divergence);
  CHECK(outlet.initial_energy > 0.0);
  CHECK(ratio <= 0.05);
  CHECK(outlet.peak_tangential < 0.5 * inflow.peak_tangential);
  CHECK(outlet.flux_error <= 1e-13);
  CHECK(outlet.divergence <= 1e-10);
}

TEST_CASE("VelocityOutlet: a face without a velocity function is refused", "[cfd][outlet][validation]") {
  const MacGrid grid({8, 4, 4}, Vec3(2, 1, 1));
  BoxBoundary bc;
  bc.set(Face::x_low, uniform_inflow(1.0)).set(Face::x_high, VelocityOutlet{});
  CHECK_THROWS_WITH(IncompressibleFlow(grid, bc, rheology::Newtonian({0.01})),
                    "BoxBoundary: VelocityOutlet on face x_high has no velocity function");
}
