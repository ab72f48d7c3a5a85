#pragma once
/// \file
/// Construction-time check of the flow engine (incompressible_flow.hpp): boundary fluxes balance
/// when no face is open.

#include <array>
#include <cmath>
#include <sstream>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/core/error.hpp"

namespace proppant::cfd::detail {

// Without an open face the projection is a pure-Neumann problem that can only remove a
// solenoidal part: a net boundary inflow would be dropped silently. Refuse it (boundary values
// at t = 0; a time-dependent Inflow must keep its flux balanced itself).
inline void require_balanced_boundary_flux(const FaceLayout& layout, const VelocityField& u) {
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s)
      if (layout.open(a, s)) return;
  std::array<double, 6> flux{};  // inflow through each face [m^3/s]
  double total = 0.0, scale = 0.0;
  for (int a = 0; a < 3; ++a) {
    if (layout.periodic(a)) continue;
    const int b = (a + 1) % 3, d = (a + 2) % 3;
    const double area = layout.h(b) * layout.h(d);
    for (int s = 0; s < 2; ++s) {
      double q_face = 0.0;
      for (Index jb = 0; jb < layout.n(b); ++jb)
        for (Index jd = 0; jd < layout.n(d); ++jd) {
          std::array<Index, 3> idx{};
          idx[b] = jb;
          idx[d] = jd;
          idx[a] = s == 0 ? 0 : layout.n(a) - 1;
          const Index cell = layout.linear(idx[0], idx[1], idx[2]);
          if (layout.is_solid(cell)) continue;  // a face closed by the solid carries nothing
          const Index q = s == 0 ? cell : cell + layout.stride(a);
          q_face += u[a][q] * area;
        }
      flux[static_cast<std::size_t>(2 * a + s)] = s == 0 ? q_face : -q_face;
      total += flux[static_cast<std::size_t>(2 * a + s)];
      scale += std::abs(q_face);
    }
  }
  if (std::abs(total) <= 1e-10 * scale) return;
  std::ostringstream os;
  os << "IncompressibleFlow: the boundary fluxes do not balance and no face is open (Outflow or "
        "ConstantPressure): net inflow "
     << total << " m^3/s (inflow per face:";
  for (int f = 0; f < 6; ++f)
    if (!layout.periodic(f / 2))
      os << " " << face_name(static_cast<Face>(f)) << " " << flux[static_cast<std::size_t>(f)];
  os << " m^3/s); the projection would drop it. Balance the inflow, leak and wall velocities, or "
        "open a face";
  throw InvalidParameter(os.str());
}

}  // namespace proppant::cfd::detail
