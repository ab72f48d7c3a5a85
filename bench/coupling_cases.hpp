#pragma once
// The cases of bench_coupling_overhead, shared with the instruction-count driver
// (bench/coupling_step_ir.cpp): a periodic slot 96 x 96 x 36 with 1000 particles at 4 cells per
// diameter, a 48^3 periodic box with one sphere at 16 cells per diameter, DEM interval N = 20.
#include "proppant/coupling.hpp"
#include "proppant/solver.hpp"

namespace proppant::bench_cases {
constexpr double h = 1e-4;  // cell [m]

inline geometry::Box slot_box() {
  return geometry::Box(
      {Vec3(96 * h, 96 * h, 36 * h),
       {96, 96, 36},
       {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::walls}});
}
inline geometry::Box cube_box() {
  return geometry::Box(
      {Vec3(48 * h, 48 * h, 48 * h),
       {48, 48, 48},
       {geometry::BoxAxis::periodic, geometry::BoxAxis::periodic, geometry::BoxAxis::periodic}});
}

template <class Solver>
Solver make(const geometry::Box& box, int particles, double d) {
  typename Solver::Params p;
  p.flow.max_time_step = 20 * 2e-7;
  p.dem.time_step = 2e-7;
  p.dem.gravity = Vec3::Zero();
  p.dem.time_step_check = dem::TimeStepCheck::allow_unsafe;
  p.interval.fixed_substeps = 20;
  Solver s(box, rheology::Newtonian({1e-3}), {dem::Material{}}, p);
  s.flow().set_drive(cfd::MeanPressureGradient{Vec3(100.0, 0.0, 0.0)});
  // Particles on a lattice with spacing 1.55 d, jittered (deterministic).
  const Vec3 L(box.params().lengths);
  Rng rng(7);
  int placed = 0;
  const double step = 1.55 * d;  // 15 x 15 x 5 sites in the slot: 1000 placed
  for (double z = 0.6 * d; z < L.z() - 0.6 * d && placed < particles; z += step)
    for (double y = 0.6 * d; y < L.y() - 0.6 * d && placed < particles; y += step)
      for (double x = 0.6 * d; x < L.x() - 0.6 * d && placed < particles; x += step) {
        dem::ParticleSpec sp;
        sp.radius = 0.5 * d;
        sp.position = Vec3(x, y, z) + 0.02 * d * Vec3(rng.uniform(), rng.uniform(), rng.uniform());
        sp.velocity = Vec3(1e-3 * rng.uniform(), 0.0, 0.0);
        s.add_particle(sp);
        if (++placed == particles) break;
      }
  if (particles == 1) {
    s.dem().particles().position[0] = 0.5 * L;
  }
  return s;
}

/// The coupled case: slot (1000 particles, 4 cells/D) or cube (one sphere, 16 cells/D).
template <class Solver>
Solver make_case(bool slot) {
  return make<Solver>(slot ? slot_box() : cube_box(), slot ? 1000 : 1, slot ? 4 * h : 16 * h);
}

/// The bare fluid step of the same grid; all_components seeds v = w = 1e-12 m/s at one face
/// so that all three momentum components are solved (bare_3d).
using BareFlow = cfd::IncompressibleFlow<rheology::Newtonian>;
inline BareFlow make_bare(bool slot, bool all_components) {
  const geometry::Box box = slot ? slot_box() : cube_box();
  cfd::FlowParams p;
  BareFlow flow(box.grid(), box.boundary(), rheology::Newtonian({1e-3}), p);
  flow.set_drive(cfd::MeanPressureGradient{Vec3(100.0, 0.0, 0.0)});
  if (all_components) {
    const Index q = box.grid().make_field().linear(5, 5, 5);
    flow.velocity(1)[q] = 1e-12;
    flow.velocity(2)[q] = 1e-12;
  }
  return flow;
}
inline constexpr double bare_dt = 20 * 2e-7;

using FD = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin,
                          coupling::FictitiousDomain<coupling::WithRotation>, geometry::Box>;
using DF = ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>, geometry::Box>;
}  // namespace proppant::bench_cases
