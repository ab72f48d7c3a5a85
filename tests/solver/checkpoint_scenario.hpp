#pragma once
// The coupled run the checkpoint tests restart: spheres settling onto the floor of a slot
// (periodic x and y, walls in z) in a viscous liquid, with wall and pair contacts (DEM contact
// history), lubrication, and an insertion region that adds spheres at random positions during
// the run (the DEM's RNG and the schemes' per-id state of particles that appear mid-run).
// 16 x 16 x 24 cells of 0.5 mm, spheres of 2 mm (4 cells per diameter). Used by
// checkpoint.test.cpp (in-process) and checkpoint_driver.cpp (the SIGKILL test).
// Stiffness: 1e6 Pa spheres with a 5e-5 s DEM step (the in-process tests); the SIGKILL driver
// asks for 4e6 Pa and a 2.5e-5 s step (inside 0.2 of the Rayleigh/Hertz time). It was raised
// when a pair of 1e6 Pa spheres passed the DEM's 10 % overlap alarm at DEM step 569 of its FD
// run; the cause was the lubrication force held explicitly over the fluid step (c dt / m ~ 90 for
// the sphere on the floor), since integrated exactly over the interval (coupling/lubrication.hpp;
// touching.test.cpp). Kept: what both test is unchanged, bitwise resume.
#include <string>

#include "proppant/solver.hpp"

namespace proppant::test {

inline geometry::Box checkpoint_box() {
  constexpr double h = 5e-4;
  return geometry::Box(
      {Vec3(16 * h, 16 * h, 24 * h),
       {16, 16, 24},
       {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::walls}});
}

template <class Solver>
typename Solver::Params checkpoint_params(double dem_step = 5e-5) {
  typename Solver::Params p;
  p.flow.density = 1200.0;
  p.flow.max_time_step = 1e-3;
  p.dem.time_step = dem_step;
  p.dem.gravity = Vec3(0.0, 0.0, -9.81);
  return p;
}

/// \param insertion_rate mass rate of the insertion region [kg/s] (a configuration parameter)
template <class Solver>
Solver make_checkpoint_run(double viscosity = 0.05, double insertion_rate = 1.5e-3, double youngs = 1e6,
                           double dem_step = 5e-5) {
  dem::Material glass;
  glass.density = 2500.0;
  glass.youngs_modulus = youngs;
  glass.restitution = 0.3;
  Solver s(checkpoint_box(), rheology::Newtonian({viscosity}), {glass}, checkpoint_params<Solver>(dem_step));
  const double r = 1e-3;
  // Four spheres resting on the floor (slightly pressed into it), three above them, touching.
  const double xs[4][2] = {{2.1e-3, 2.0e-3}, {4.3e-3, 2.2e-3}, {2.4e-3, 4.4e-3}, {5.9e-3, 5.8e-3}};
  for (const auto& xy : xs) {
    dem::ParticleSpec sp;
    sp.radius = r;
    sp.position = Vec3(xy[0], xy[1], 0.99 * r);
    s.add_particle(sp);
  }
  for (int k = 0; k < 3; ++k) {
    dem::ParticleSpec sp;
    sp.radius = r;
    sp.position = Vec3(2.2e-3 + 1.5e-3 * k, 2.1e-3 + 0.9e-3 * k, 2.9 * r + 2.3e-3 * k);
    sp.velocity = Vec3(0.0, 0.0, -0.02);
    s.add_particle(sp);
  }
  dem::InsertionParams in;
  in.lo = Vec3(1.5e-3, 1.5e-3, 8.5e-3);
  in.hi = Vec3(6.5e-3, 6.5e-3, 10.5e-3);
  in.radius = r;
  in.mass_rate = insertion_rate;
  in.velocity = Vec3(0.0, 0.0, -0.01);
  s.dem().add_insertion_region(in);
  return s;
}

}  // namespace proppant::test
