#pragma once
/// \file
/// Checkpoint and restart of a planar fracture run through the shared byte format of
/// io/checkpoint.hpp: the whole FractureState (mesh, fields, level sets, footprint with its tip
/// data, tip velocities, arrival times, volume ledger, counters) and the run statistics, behind a
/// digest of the rock, fluid, injection and numerical controls (a restart with other parameters
/// is refused, naming the file). A run resumed from a checkpoint continues bit for bit as the
/// uninterrupted run (tests/fracture/checkpoint.test.cpp).

#include <filesystem>
#include <string>
#include <vector>

#include "proppant/fracture/simulator.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::fracture {

namespace detail {
inline constexpr const char* checkpoint_kind = "proppant::fracture::PlanarFracture";

inline std::uint64_t parameter_digest(const PlanarFracture& sim) {
  io::BinaryOut b;
  const Solid& so = sim.solid();
  const Fluid& fl = sim.fluid();
  const Injection& in = sim.injection();
  const SimulationControls& c = sim.controls();
  b << so.youngs_modulus << so.poisson_ratio << so.toughness << so.leak_off_coefficient << so.pore_pressure
    << so.stress.interfaces << so.stress.stresses;
  b << fl.consistency << fl.flow_index << fl.density;
  b << in.times << in.rates << in.x << in.z << in.perforation_height;
  b << static_cast<int>(c.step.front) << static_cast<int>(c.step.asymptote) << c.step.front_tolerance
    << c.step.max_front_iterations << c.step.prefactor << c.step.stagnant_velocity << c.step.ehl.tolerance
    << c.step.ehl.max_iterations << c.step.ehl.anderson_depth << c.step.ehl.linear_tolerance
    << c.step.ehl.gmres_restart << c.step.ehl.near_field_radius << c.step.ehl.ilu_drop_tolerance
    << c.step.ehl.ilu_fill_factor << c.remeshing << c.gravity << c.max_time_step;
  return io::detail::fnv1a(b.bytes());
}

inline void write_front_cells(io::BinaryOut& o, const std::vector<FrontCell>& v) {
  o << static_cast<std::uint64_t>(v.size());
  for (const FrontCell& f : v) o << f.cell << f.l << f.alpha << f.zero_vertex << f.fill;
}
inline void read_front_cells(io::BinaryIn& in, std::vector<FrontCell>& v) {
  std::uint64_t n = 0;
  in >> n;
  if (n > in.remaining()) throw IoError("checkpoint " + in.where() + ": bad tip-cell count");
  v.resize(static_cast<std::size_t>(n));
  for (FrontCell& f : v) in >> f.cell >> f.l >> f.alpha >> f.zero_vertex >> f.fill;
}
}  // namespace detail

/// Write the run's state to `file` (atomically: a temporary file renamed into place).
inline void save_checkpoint(const std::filesystem::path& file, const PlanarFracture& sim) {
  io::CheckpointWriter w(file, detail::checkpoint_kind, detail::parameter_digest(sim));
  const FractureState& s = sim.state();
  w.section("mesh", [&](io::BinaryOut& o) {
    o << s.mesh.nx() << s.mesh.nz() << s.mesh.x_min() << s.mesh.z_min() << s.mesh.hx() << s.mesh.hz();
  });
  w.section("fields", [&](io::BinaryOut& o) {
    o << s.time << s.w << s.p << s.phi << s.phi_prev << s.arrival << s.vertex_arrival << s.w_max << s.leaked
      << s.min_width << s.last_dw << s.closed << s.tip_velocity;
    o << s.injected_volume << s.leaked_volume << s.last_dt << s.last_volume_change << s.last_leak_volume
      << s.steps << s.remeshings;
  });
  w.section("footprint", [&](io::BinaryOut& o) {
    const Footprint& f = s.footprint;
    o << f.channel << f.ribbon << f.status << f.newly_channel;
    detail::write_front_cells(o, f.tip);
    detail::write_front_cells(o, f.traversed);
  });
  w.section("statistics", [&](io::BinaryOut& o) {
    const RunStatistics& r = sim.statistics();
    o << r.steps << r.failed_attempts << r.remeshings << r.ehl_iterations << r.linear_iterations
      << r.front_iterations;
  });
  w.commit();
}

/// Restore the state written by save_checkpoint into a simulator built with the same parameters.
inline void load_checkpoint(const std::filesystem::path& file, PlanarFracture& sim) {
  const io::CheckpointReader r(file, detail::checkpoint_kind, detail::parameter_digest(sim));
  Index nx = 0, nz = 0;
  double x0 = 0, z0 = 0, hx = 0, hz = 0;
  r.section("mesh", [&](io::BinaryIn& in) { in >> nx >> nz >> x0 >> z0 >> hx >> hz; });
  FractureState s(Mesh::from_cells(nx, nz, x0, z0, hx, hz));
  r.section("fields", [&](io::BinaryIn& in) {
    in >> s.time >> s.w >> s.p >> s.phi >> s.phi_prev >> s.arrival >> s.vertex_arrival >> s.w_max >>
        s.leaked >> s.min_width >> s.last_dw >> s.closed >> s.tip_velocity;
    in >> s.injected_volume >> s.leaked_volume >> s.last_dt >> s.last_volume_change >> s.last_leak_volume >>
        s.steps >> s.remeshings;
  });
  r.section("footprint", [&](io::BinaryIn& in) {
    Footprint& f = s.footprint;
    in >> f.channel >> f.ribbon >> f.status >> f.newly_channel;
    detail::read_front_cells(in, f.tip);
    detail::read_front_cells(in, f.traversed);
  });
  RunStatistics st;
  r.section("statistics", [&](io::BinaryIn& in) {
    in >> st.steps >> st.failed_attempts >> st.remeshings >> st.ehl_iterations >> st.linear_iterations >>
        st.front_iterations;
  });
  if (s.w.size() != s.mesh.size() || s.phi.size() != static_cast<std::size_t>(s.mesh.size()) ||
      s.footprint.status.size() != static_cast<std::size_t>(s.mesh.size()))
    throw IoError("load_checkpoint: " + file.string() + " holds fields of the wrong size for its mesh");
  sim.reset(std::move(s));
  sim.set_statistics(st);
}

}  // namespace proppant::fracture
