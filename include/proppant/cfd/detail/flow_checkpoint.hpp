#pragma once
/// \file
/// Save and load of the whole state of an IncompressibleFlow (io/checkpoint.hpp's byte format):
/// what a resumed run needs to continue bitwise identically.
///
/// State (section "flow", in this order): time, step count, the last two step sizes, the AB2
/// flag, the dormant components, the last StepReport; u (3 components), body force (3), the AB2
/// history of the advection term (3), p, the last pressure increment; the drive (kind, its
/// values, the controller's gradient); the solid cells (checked against the running mask) and
/// the solid's velocity on its faces (per component: empty at rest, else one value a face); the
/// shear-dependent viscosity's state (eta at cells and edges, u^{n-1}, the explicit remainder).
/// Each field is written whole (ghosts included), raw doubles: no decimal round trip.
/// Not state: FFT plans, solver scratch and the AB2 work array (rebuilt or overwritten before
/// being read in every step). The configuration digest hashes the grid, the face conditions
/// (an Inflow by its kind only: its function cannot be hashed), FlowParams, the fluid (its
/// viscosity at five shear rates) and the policies' names.

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/periodic_drive.hpp"
#include "proppant/core/field.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::cfd::detail {

inline void put_field(io::BinaryOut& out, const Field3<double>& f) {
  out << static_cast<std::uint64_t>(f.storage_size());
  out.write_array(f.data(), static_cast<std::size_t>(f.storage_size()));
}
inline void get_field(io::BinaryIn& in, Field3<double>& f, const char* what) {
  in.expect(static_cast<std::uint64_t>(f.storage_size()), std::string("size of field ") + what);
  in.read_array(f.data(), static_cast<std::size_t>(f.storage_size()));
}

inline void put_drive(io::BinaryOut& out, const PeriodicDrive& d) {
  out << static_cast<std::uint32_t>(d.index());
  Vec3 g = Vec3::Zero();
  int axis = 0;
  double bulk = 0.0;
  if (const auto* m = std::get_if<MeanPressureGradient>(&d)) g = m->gradient;
  if (const auto* f = std::get_if<FlowRateControl>(&d)) axis = f->axis, bulk = f->bulk_velocity;
  out.write_array(g.data(), 3);
  out << axis << bulk;
}
inline PeriodicDrive get_drive(io::BinaryIn& in) {
  std::uint32_t kind = 0;
  in >> kind;
  Vec3 g;
  in.read_array(g.data(), 3);
  int axis = 0;
  double bulk = 0.0;
  in >> axis >> bulk;
  switch (kind) {
    case 0: return NoDrive{};
    case 1: return MeanPressureGradient{g};
    case 2: return FlowRateControl{axis, bulk};
    default: throw IoError("checkpoint " + in.where() + ": unknown drive kind " + std::to_string(kind));
  }
}

/// Configuration bytes of the face conditions (an Inflow or VelocityOutlet: its kind only).
inline void put_boundary(io::BinaryOut& out, const BoxBoundary& bc) {
  for (int f = 0; f < 6; ++f) {
    const FaceCondition& c = bc[static_cast<Face>(f)];
    out << static_cast<std::uint32_t>(c.index());
    if (const auto* m = std::get_if<MovingWall>(&c)) out.write_array(m->velocity.data(), 3);
    if (const auto* pw = std::get_if<PorousWall>(&c)) out << pw->leak_velocity;
    if (const auto* cp = std::get_if<ConstantPressure>(&c)) out << cp->pressure;
  }
}

/// The friend of IncompressibleFlow that reads and writes its private state.
struct FlowCheckpoint {
  template <class Flow>
  static std::uint64_t digest(const Flow& f) {
    io::BinaryOut b;
    for (int a = 0; a < 3; ++a) b << f.grid_.cells(a) << f.grid_.length(a) << f.grid_.origin()[a];
    put_boundary(b, f.bc_);
    const auto& p = f.params_;
    b << p.density << p.cfl << p.cfl_limit << p.max_time_step << p.momentum_tolerance
      << p.momentum_max_iterations << p.pressure_tolerance << p.pressure_max_iterations
      << static_cast<int>(p.planning) << static_cast<int>(p.direct_momentum_solve)
      << static_cast<int>(p.viscous_splitting) << static_cast<int>(p.verify_direct_solves)
      << static_cast<int>(p.solid_treatment) << p.immersed_viscous_limit;
    for (double rate : {0.0, 1e-3, 1.0, 1e2, 1e4}) b << f.viscosity_.fluid().viscosity(rate);
    return io::detail::fnv1a(b.bytes());
  }

  template <class Flow>
  static void save(const Flow& f, io::BinaryOut& out) {
    out << f.time_ << f.steps_ << f.dt_old_ << f.dt_before_ << static_cast<int>(f.has_old_);
    for (int c = 0; c < 3; ++c) out << static_cast<int>(f.dormant_[c]);
    out << f.report_.time_step << f.report_.courant << f.report_.momentum_iterations
        << f.report_.pressure_iterations;
    for (int c = 0; c < 3; ++c) put_field(out, f.u_[c]);
    for (int c = 0; c < 3; ++c) put_field(out, f.force_[c]);
    for (int c = 0; c < 3; ++c) put_field(out, f.expl_old_[c]);
    put_field(out, f.p_);
    put_field(out, f.projection_.pressure_increment());
    put_drive(out, f.drive_.drive());
    out.write_array(f.drive_.gradient().data(), 3);
    std::vector<std::uint8_t> solid;
    f.layout_.for_cells(
        [&](Index, Index, Index, Index q) { solid.push_back(f.layout_.is_solid(q) ? 1 : 0); });
    out << solid;
    for (int c = 0; c < 3; ++c) out << f.solid_.values(c);  // a moving solid's face velocities
    f.viscosity_.save(out);
  }

  template <class Flow>
  static void load(Flow& f, io::BinaryIn& in) {
    int has_old = 0;
    in >> f.time_ >> f.steps_ >> f.dt_old_ >> f.dt_before_ >> has_old;
    f.has_old_ = has_old != 0;
    for (int c = 0; c < 3; ++c) {
      int d = 0;
      in >> d;
      f.dormant_[c] = d != 0;
    }
    in >> f.report_.time_step >> f.report_.courant >> f.report_.momentum_iterations >>
        f.report_.pressure_iterations;
    static const char* un[3] = {"u", "v", "w"};
    for (int c = 0; c < 3; ++c) get_field(in, f.u_[c], un[c]);
    for (int c = 0; c < 3; ++c) get_field(in, f.force_[c], "body force");
    for (int c = 0; c < 3; ++c) get_field(in, f.expl_old_[c], "advection history");
    get_field(in, f.p_, "p");
    get_field(in, f.projection_.pressure_increment(), "pressure increment");
    const PeriodicDrive drive = get_drive(in);
    Vec3 g;
    in.read_array(g.data(), 3);
    f.drive_.set(drive, f.layout_);
    f.drive_.restore_gradient(g);
    std::vector<std::uint8_t> solid, saved;
    f.layout_.for_cells(
        [&](Index, Index, Index, Index q) { solid.push_back(f.layout_.is_solid(q) ? 1 : 0); });
    in >> saved;
    if (saved != solid)
      throw IoError("checkpoint " + in.where() + ": the solid mask differs from the running configuration");
    for (int c = 0; c < 3; ++c) {
      std::vector<double> v;
      in >> v;
      if (!f.solid_.set_values(c, std::move(v)))
        throw IoError("checkpoint " + in.where() + ": the solid velocity of component " + std::to_string(c) +
                      " does not match the solid faces");
    }
    f.viscosity_.load(in);
  }
};

}  // namespace proppant::cfd::detail
