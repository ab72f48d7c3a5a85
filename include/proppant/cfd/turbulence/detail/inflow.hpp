#pragma once
/// \file
/// k and epsilon in the ghost cells beyond Inflow faces, shared by the k-epsilon closures
/// (k_epsilon.hpp, launder_sharma.hpp): a prescribed function of the face point, or from a
/// turbulence intensity I and length scale l,
///     k_in = 3/2 (I <|u_n|>)^2,   eps_in = C_mu^(3/4) k_in^(3/2) / l,
/// <|u_n|> the face-mean inflow speed; l = 0 means 0.14 times the face's extent across its walls
/// (0.07 hydraulic diameters of a slot; where no wall crosses the face, the smaller extent).
/// Units: SI.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/turbulence.hpp"
#include "proppant/core/error.hpp"

namespace proppant::cfd {

/// A pair of turbulence values at one point.
struct KEpsilonValue {
  double k = 0.0;            ///< turbulent kinetic energy [m^2/s^2]
  double dissipation = 0.0;  ///< epsilon (the low-Re model: its eps~) [m^2/s^3]
};

namespace detail {

/// One ghost cell beyond an Inflow face and the values it holds.
struct TurbulenceInflowGhost {
  Index ghost;
  KEpsilonValue value;
};

/// Collect the inflow ghosts of every Inflow face into out (cleared first).
inline void turbulence_inflow(const TurbulenceFlowState& s, const MacGrid& grid, double c_mu,
                              double intensity, double length_scale,
                              const std::function<KEpsilonValue(const Vec3&)>& inflow, std::string_view who,
                              std::vector<TurbulenceInflowGhost>& out) {
  const FaceLayout& L = s.layout;
  const BoxBoundary& bc = s.ghosts.boundary();
  out.clear();
  for (int a = 0; a < 3; ++a) {
    if (L.periodic(a)) continue;
    for (int side = 0; side < 2; ++side) {
      if (!std::holds_alternative<Inflow>(bc.at(a, side))) continue;
      const int b = (a + 1) % 3, d = (a + 2) % 3;
      const Index sa = L.stride(a);
      auto for_face = [&](auto&& f) {
        for (Index jb = 0; jb < L.n(b); ++jb)
          for (Index jd = 0; jd < L.n(d); ++jd) {
            std::array<Index, 3> idx{};
            idx[b] = jb;
            idx[d] = jd;
            idx[a] = side == 0 ? 0 : L.n(a) - 1;
            const Index q = L.linear(idx[0], idx[1], idx[2]);
            if (L.is_solid(q)) continue;
            f(idx, side == 0 ? q : q + sa, side == 0 ? q - sa : q + sa);
          }
      };
      if (inflow) {
        for_face([&](const std::array<Index, 3>& idx, Index, Index ghost) {
          Vec3 x = grid.cell_centre(idx[0], idx[1], idx[2]);
          x[a] += (side == 0 ? -0.5 : 0.5) * L.h(a);
          const KEpsilonValue v = inflow(x);
          if (!(v.k > 0.0) || !(v.dissipation > 0.0) || !std::isfinite(v.k) || !std::isfinite(v.dissipation))
            throw InvalidParameter(
                std::string(who) + ": Params::inflow returned k = " + proppant::detail::format_value(v.k) +
                ", dissipation = " + proppant::detail::format_value(v.dissipation) + " on face " +
                face_name(make_face(a, side)) + "; both must be in (0, inf)");
          out.push_back({ghost, v});
        });
        continue;
      }
      double sum = 0.0, count = 0.0;
      for_face([&](const std::array<Index, 3>&, Index face, Index) {
        sum += std::abs(s.velocity[a][face]);
        count += 1.0;
      });
      const double speed = count > 0.0 ? sum / count : 0.0;
      const double k_in = std::max(1.5 * std::pow(intensity * speed, 2), 1e-300);
      double l = length_scale;
      if (l <= 0.0) {
        double across = std::numeric_limits<double>::infinity(), smallest = across;
        for (int c : {b, d}) {
          smallest = std::min(smallest, grid.length(c));
          if (!L.periodic(c)) across = std::min(across, grid.length(c));
        }
        l = 0.14 * (std::isfinite(across) ? across : smallest);
      }
      const double e_in = std::pow(c_mu, 0.75) * k_in * std::sqrt(k_in) / l;
      for_face([&](const std::array<Index, 3>&, Index, Index ghost) {
        out.push_back({ghost, KEpsilonValue{k_in, e_in}});
      });
    }
  }
}

}  // namespace detail
}  // namespace proppant::cfd
