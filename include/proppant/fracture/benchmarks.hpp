#pragma once
/// \file
/// PyFrac 1.1.1's benchmark set-ups in one place, for the tests, example 10 and the benchmarks that
/// compare with them (docs/validation.md, fracture rows):
///   radial M  benchmarks/simulparam_and_tolerances.py: E 3.3e10 Pa, nu 0.4, Q0 1e-3 m^3/s,
///             mu 1.1e-3 Pa s, K_Ic 0.5 Pa m^(1/2) (negligible: K' s^(1/2) / E' ~ 1e-11 m^(1/2)),
///             41 x 41 cells on +-0.3 m, started from the M vertex at R = 0.1 m, explicit front,
///             the viscosity tip asymptote;
///   radial K  the same rock with K_Ic 1e6 Pa m^(1/2) and an inviscid fluid (mu 0), started from
///             the K vertex at R = 0.15 m, the toughness tip asymptote;
///   height contained  examples/Ex2_height_contained_CPC.py: the radial M material, sigma 1 MPa
///             in the layer |z| < h/2 (h = 6 m) and 7.5 MPa in the barriers, started from the M
///             vertex at R = 2 m, the mesh extended along x as the fracture lengthens.
/// A Setup is plain data: change a member (leak-off, tip asymptote, schedule) and build the run
/// from it; start() is the radial start the benchmark uses on a given mesh.
/// Units: SI.

#include "proppant/fracture/initial_state.hpp"
#include "proppant/fracture/simulator.hpp"

namespace proppant::fracture::benchmarks {

/// Material, injection, controls and start of one benchmark.
struct Setup {
  Solid solid;
  Fluid fluid;
  Injection injection;
  SimulationControls controls;
  RadialVertex vertex = RadialVertex::viscosity;  ///< the vertex solution the run starts from
  double start_radius = 0.1;                      ///< [m]

  /// The benchmark's start state on `mesh`.
  FractureState start(const Mesh& mesh) const {
    return radial_start(mesh, solid, fluid, injection, vertex, start_radius);
  }
};

/// The benchmarks' mesh: n x n cells on +-0.3 m (n odd, PyFrac's 41 by default).
inline Mesh radial_mesh(Index n = 41) { return Mesh::centred(n, n, 0.3, 0.3); }

/// Radial fracture in the viscosity-storage (M) vertex; Carter leak-off C_L [m/s^(1/2)] if given.
inline Setup radial_viscosity(double leak_off_coefficient = 0.0) {
  Setup s;
  s.solid.youngs_modulus = 3.3e10;
  s.solid.poisson_ratio = 0.4;
  s.solid.toughness = 0.5;
  s.solid.leak_off_coefficient = leak_off_coefficient;
  s.fluid.consistency = 1.1e-3;
  s.injection.rates = {1e-3};
  s.controls.step.front = FrontAdvance::explicit_front;
  s.controls.step.asymptote = TipAsymptote::viscosity;
  s.vertex = RadialVertex::viscosity;
  s.start_radius = 0.1;
  return s;
}

/// Radial fracture in the toughness (K) vertex.
inline Setup radial_toughness() {
  Setup s = radial_viscosity();
  s.solid.toughness = 1e6;
  s.fluid.consistency = 0.0;
  s.controls.step.asymptote = TipAsymptote::toughness;
  s.vertex = RadialVertex::toughness;
  s.start_radius = 0.15;
  return s;
}

/// Height-contained growth between stress barriers (the layer of height h centred on z = 0).
inline Setup height_contained(double layer_height = 6.0) {
  require_positive("benchmarks::height_contained", "layer_height", layer_height);
  Setup s = radial_viscosity();
  s.solid.stress = StressProfile{{-0.5 * layer_height, 0.5 * layer_height}, {7.5e6, 1e6, 7.5e6}};
  s.controls.extend_length = true;
  s.start_radius = 2.0;
  return s;
}

/// The height-contained benchmark's mesh: nz x nz square cells on a square 1.7 h tall (10.2 m for
/// h = 6 m; nz odd, 33 by default: 0.31 m cells, 19.4 across the layer).
inline Mesh height_contained_mesh(Index nz = 33, double layer_height = 6.0) {
  if (nz % 2 == 0 || nz < 11)
    throw_invalid("benchmarks::height_contained_mesh", "nz", static_cast<double>(nz), "odd, >= 11");
  require_positive("benchmarks::height_contained_mesh", "layer_height", layer_height);
  const double half = 0.5 * 1.7 * layer_height;
  return Mesh::centred(nz, nz, half, half);
}

}  // namespace proppant::fracture::benchmarks
