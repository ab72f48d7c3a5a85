#pragma once
/// \file
/// Internal: the sphere-wall force pass of the DEM engine over the particle-wall candidates
/// of the last rebuild. Include proppant/dem/simulation.hpp instead.
///
/// A candidate touches when the distance from the centre to the wall's closest point is below
/// the radius; it then gets the pair kinematics of contact_lanes.hpp with the wall as body j
/// (rigid, R* = r_i, m* = m_i, translating with its prescribed velocity, no spin) and the
/// contact law through its `force()`. A separated candidate's history is cleared. Each wall
/// sums the reactions: force -F and torque (x_i - r_i n) x (-F) about the origin, at the point
/// where the particle's lever arm applies F, so that momentum and angular momentum balance.

#include <cstddef>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/dem/contact/detail/contact_lanes.hpp"
#include "proppant/dem/detail/contact_history.hpp"
#include "proppant/dem/detail/dem_monitor.hpp"
#include "proppant/dem/material.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/dem/wall.hpp"

namespace proppant::dem::detail {

/// The engine's walls and what belongs to each: material, prescribed velocity, the reaction
/// force and torque of the last evaluation, and the displacement since the last list build.
template <class WallVariant>
struct WallSet {
  std::vector<WallVariant> walls;
  std::vector<std::optional<Index>> material;  ///< empty: rigid
  std::vector<Vec3> velocity;                  ///< [m/s]
  std::vector<Vec3> force;                     ///< on the wall, last evaluation [N]
  std::vector<Vec3> torque;                    ///< on the wall about the origin, last evaluation [N m]
  std::vector<Vec3> shift;                     ///< displacement since the last list build [m]

  std::size_t size() const { return walls.size(); }
  void add(WallVariant w, std::optional<Index> m, const Vec3& v) {
    walls.push_back(std::move(w));
    material.push_back(m);
    velocity.push_back(v);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    shift.push_back(Vec3::Zero());
  }
  /// Translate every moving wall by its velocity times dt; true when one moved more than
  /// `limit` since the last build (then the lists need a rebuild).
  bool move(double dt, double limit) {
    bool far = false;
    for (std::size_t k = 0; k < walls.size(); ++k) {
      if (velocity[k].isZero(0.0)) continue;
      const Vec3 d = dt * velocity[k];
      std::visit([&](auto& w) { w.translate(d); }, walls[k]);
      shift[k] += d;
      far = far || shift[k].squaredNorm() > limit * limit;
    }
    return far;
  }
  double distance(std::size_t w, const Vec3& x) const {
    return std::visit([&](const auto& wall) { return wall.closest(x).distance; }, walls[w]);
  }
};

/// What the wall pass reads besides the particles and walls.
struct WallPassData {
  const std::vector<PairMaterial>* pair;        ///< particle material x wall material
  const std::vector<PairMaterial>* rigid_pair;  ///< per particle material, rigid wall
  double dt;
  double overlap_limit;
};

/// Wall contacts of the candidates `entries`; returns how many touch.
template <class Law, class WallVariant>
long long wall_forces(const Law& law, ParticleSet& P, std::vector<WallEntry>& entries,
                      WallSet<WallVariant>& ws, const WallPassData& d, DemMonitor& monitor) {
  const std::size_t n = P.position.size();
  const std::size_t nm = d.rigid_pair->size();
  for (std::size_t k = 0; k < ws.size(); ++k) {
    ws.force[k].setZero();
    ws.torque[k].setZero();
  }
  long long contacts = 0;
  for (auto& e : entries) {
    const auto i = static_cast<std::size_t>(e.particle);
    const auto wi = static_cast<std::size_t>(e.wall);
    const double r = P.radius[i];
    const WallTouch t =
        std::visit([&](const auto& wall) { return wall.closest(P.position[i]); }, ws.walls[wi]);
    if (t.distance >= r) {
      e.history.setZero();
      continue;
    }
    ++contacts;
    const double li = r;  // full radius as for pairs
    ContactLanes<double> c;
    c.nx = t.normal.x();
    c.ny = t.normal.y();
    c.nz = t.normal.z();
    c.overlap = r - t.distance;
    const Vec3& v = P.velocity[i];
    const Vec3& vw = ws.velocity[wi];
    const Vec3& w = P.angular_velocity[i];
    slip_kinematics(v.x() - vw.x(), v.y() - vw.y(), v.z() - vw.z(), li * w.x(), li * w.y(), li * w.z(), c);
    ContactKinematics k;
    k.normal = t.normal;
    k.overlap = c.overlap;
    k.normal_velocity = c.normal_velocity;
    k.tangential_velocity = Vec3(c.tx, c.ty, c.tz);
    k.effective_radius = r;
    k.effective_mass = 1.0 / P.inverse_mass[i];
    const auto& wm = ws.material[wi];
    const auto mi = static_cast<std::size_t>(P.material[i]);
    const PairMaterial& pm = wm ? (*d.pair)[mi * nm + static_cast<std::size_t>(*wm)] : (*d.rigid_pair)[mi];
    const Vec3 f = law.force(pm, k, e.history, d.dt);
    P.force[i] += f;
    P.torque[i] += li * f.cross(t.normal);
    ws.force[wi] -= f;
    ws.torque[wi] -= (P.position[i] - li * t.normal).cross(f);
    if (c.overlap > d.overlap_limit * r) monitor.note_overlap(c.overlap / r, i, n + wi);
  }
  return contacts;
}

}  // namespace proppant::dem::detail
