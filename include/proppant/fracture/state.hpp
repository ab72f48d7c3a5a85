#pragma once
/// \file
/// The whole state of a planar fracture between two time steps (what a checkpoint stores):
/// mesh, time, widths, pressures, level set, cell lists, tip velocities, arrival times, the
/// volume ledger (injected, leaked) and the re-meshing count; plus the start-up states used by the
/// verification cases (a footprint traced from an exact signed distance, PyFrac's
/// get_radial_survey_cells / generate_footprint).
/// Units: SI.

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/fracture/front.hpp"
#include "proppant/fracture/level_set.hpp"
#include "proppant/fracture/mesh.hpp"

namespace proppant::fracture {

inline constexpr double not_reached = std::numeric_limits<double>::quiet_NaN();

/// Everything that evolves.
struct FractureState {
  explicit FractureState(const Mesh& m)
      : mesh(m),
        w(VecX::Zero(m.size())),
        p(VecX::Zero(m.size())),
        phi(static_cast<std::size_t>(m.size()), far_distance),
        phi_prev(static_cast<std::size_t>(m.size()), far_distance),
        arrival(VecX::Constant(m.size(), not_reached)),
        vertex_arrival(VecX::Constant(m.size(), not_reached)),
        w_max(VecX::Zero(m.size())),
        leaked(VecX::Zero(m.size())),
        min_width(VecX::Zero(m.size())),
        last_dw(VecX::Zero(m.size())) {}

  Mesh mesh;
  double time = 0;                   ///< [s]
  VecX w;                            ///< width per cell [m]
  VecX p;                            ///< fluid pressure per crack cell [Pa]
  std::vector<double> phi;           ///< signed distance to the front [m] (< 0 inside)
  std::vector<double> phi_prev;      ///< the level set one step earlier (velocities after re-meshing)
  Footprint footprint;               ///< channel, tip (with l, alpha, fill), ribbon
  std::vector<double> tip_velocity;  ///< front velocity of each footprint.tip cell [m/s]
  VecX arrival;                      ///< time the front reached each cell (channel cells) [s]
  VecX vertex_arrival;               ///< time the front passed the zero vertex of a tip cell [s]
  VecX w_max;                        ///< largest width each cell has had [m]
  VecX leaked;                       ///< cumulative leak-off volume per cell [m^3]
  VecX min_width;                    ///< width below which a cell cannot close (proppant pack) [m]
  std::vector<Index> closed;         ///< cells held at their contact width in the last step
  double injected_volume = 0;        ///< fluid injected since t = 0 (initial volume included) [m^3]
  double leaked_volume = 0;          ///< fluid leaked since t = 0 [m^3]
  double last_dt = 0;                ///< the last accepted time step [s]
  double last_volume_change = 0;     ///< relative volume change of that step (time-step control)
  VecX last_dw;                      ///< width change of that step per cell (the next EHL guess) [m]
  double last_leak_volume = 0;       ///< fluid leaked during that step [m^3]
  int steps = 0;                     ///< accepted steps
  int remeshings = 0;                ///< domain doublings so far

  /// Stored fluid volume [m^3].
  double volume() const { return w.sum() * mesh.cell_area(); }
  /// injected - stored - leaked, relative to the injected volume (mass balance; 0 to round-off).
  double mass_balance_error() const {
    return (injected_volume - volume() - leaked_volume) / std::max(injected_volume, 1e-300);
  }
  std::vector<Index> crack() const { return footprint.crack(); }
};

/// Distances of the front's crossing points with the cell edges from a point (PyFrac's Ffront).
inline std::vector<double> front_point_distances(const FractureState& s, double x0, double z0) {
  std::vector<double> d;
  for (const FrontCell& f : s.footprint.tip)
    for (const Vec2& p : front_segment(s.mesh, f)) d.push_back(std::hypot(p[0] - x0, p[1] - z0));
  return d;
}

/// Mean distance of the front from (x0, z0): the radius of a radial fracture [m].
inline double mean_front_radius(const FractureState& s, double x0, double z0) {
  const auto d = front_point_distances(s, x0, z0);
  double sum = 0;
  for (double v : d) sum += v;
  return d.empty() ? 0.0 : sum / static_cast<double>(d.size());
}

/// Fracture area (channel cells plus the filled part of tip cells) [m^2].
inline double fracture_area(const FractureState& s) {
  double a = static_cast<double>(s.footprint.channel.size());
  for (const FrontCell& f : s.footprint.tip) a += f.fill;
  return a * s.mesh.cell_area();
}

/// The footprint enclosed by a prescribed signed distance d(x, z) (< 0 inside): cells with all four
/// vertices inside form the channel; the level set starts from the exact distances of the inside
/// cells within two cell diagonals of the front and is marched outward; the front is reconstructed
/// in the remaining cells (PyFrac's generate_footprint).
inline void trace_footprint(FractureState& s, const std::function<double(double, double)>& distance) {
  const Mesh& m = s.mesh;
  std::vector<Index> inner, seeds;
  std::vector<char> outside(static_cast<std::size_t>(m.size()), 0), inside(outside.size(), 0);
  for (Index c = 0; c < m.size(); ++c) {
    bool all_in = true;
    for (double sx : {-0.5, 0.5})
      for (double sz : {-0.5, 0.5})
        all_in = all_in && distance(m.x(c) + sx * m.hx(), m.z(c) + sz * m.hz()) <= 0.0;
    const double dc = distance(m.x(c), m.z(c));
    if (all_in) {
      inner.push_back(c);
      if (dc > -2.0 * m.diagonal()) {
        seeds.push_back(c);
        s.phi[static_cast<std::size_t>(c)] = dc;
      } else {
        inside[static_cast<std::size_t>(c)] = 1;
      }
    } else {
      outside[static_cast<std::size_t>(c)] = 1;
    }
  }
  march_outward(m, s.phi, seeds, outside);
  march_inward(m, s.phi, seeds, inside);
  std::vector<Index> candidates;
  for (Index c = 0; c < m.size(); ++c)
    if (outside[static_cast<std::size_t>(c)]) candidates.push_back(c);
  s.footprint = update_lists(m, inner, reconstruct_front(m, s.phi, candidates), s.phi);
  s.phi_prev = s.phi;
}

}  // namespace proppant::fracture
