#pragma once
/// \file
/// Plane counter (dissertation 6.2.1): a planar convex quadrilateral given by 4 corner points
/// that records the cumulative number and mass of particles whose centre crosses it, separately
/// for each direction, and optionally deletes them (counters 2 and 3 of the branched slot).
/// A crossing is a sign change of the signed distance (x - p0).n between the start and end of
/// a step's drift, with the crossing point (linear interpolation) inside the polygon.
/// Each crossing appends (time, cumulative mass) to the record from which the least-squares
/// mass rate (eqs. 3.8, 6.8) is taken (see mass_rate.hpp). Units: m, kg, s.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/dem/detail/checkpoint_io.hpp"
#include "proppant/dem/wall.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::dem {

/// What a counter does with the particles it counts.
enum class CounterAction {
  count,            ///< count and let them pass
  count_and_delete  ///< count and remove them from the simulation
};

/// Cumulative record of one direction of a counter.
struct CrossingRecord {
  long long count = 0;                  ///< particles crossed [-]
  double mass = 0;                      ///< mass crossed [kg]
  std::vector<double> time;             ///< time of each crossing [s]
  std::vector<double> cumulative_mass;  ///< cumulative mass after each crossing [kg]
};

class PlaneCounter {
 public:
  /// Corners in order around the rectangle; the positive direction is the polygon normal
  /// (right-hand rule over the corner order).
  PlaneCounter(const std::array<Vec3, 4>& corners, CounterAction action = CounterAction::count)
      : polygon_(PolygonWall::rectangle(corners[0], corners[1], corners[2], corners[3])), action_(action) {}

  const Vec3& normal() const { return polygon_.normal(); }
  CounterAction action() const { return action_; }
  const CrossingRecord& positive() const { return positive_; }  ///< crossings along +normal
  const CrossingRecord& negative() const { return negative_; }  ///< crossings along -normal

  /// +1 / -1 when the segment a -> b crosses the polygon along +normal / -normal, else 0.
  int crossing(const Vec3& a, const Vec3& b) const {
    const Vec3& p0 = polygon_.vertices()[0];
    const double sa = (a - p0).dot(polygon_.normal());
    const double sb = (b - p0).dot(polygon_.normal());
    int dir = 0;
    if (sa < 0.0 && sb >= 0.0)
      dir = 1;
    else if (sa >= 0.0 && sb < 0.0)
      dir = -1;
    else
      return 0;
    const Vec3 q = a + (b - a) * (sa / (sa - sb));
    return (polygon_.closest_point(q) - q).squaredNorm() <= 1e-24 * (1.0 + q.squaredNorm()) ? dir : 0;
  }

  /// Record a crossing of mass m at time t in direction dir (+1/-1).
  void record(int dir, double m, double t) {
    CrossingRecord& r = dir > 0 ? positive_ : negative_;
    ++r.count;
    r.mass += m;
    r.time.push_back(t);
    r.cumulative_mass.push_back(r.mass);
  }

  /// Write the counter (geometry, action, both records) for a checkpoint.
  void save(io::BinaryOut& out) const {
    detail::WallCheckpoint::save(out, polygon_);
    out << static_cast<std::int32_t>(action_);
    for (const CrossingRecord* r : {&positive_, &negative_})
      out << r->count << r->mass << r->time << r->cumulative_mass;
  }
  /// Read what save() wrote.
  static PlaneCounter load(io::BinaryIn& in) {
    PlaneCounter c(detail::WallCheckpoint::load_polygon(in));
    std::int32_t a = 0;
    in >> a;
    if (a != 0 && a != 1) throw IoError("checkpoint " + in.where() + ": unknown counter action");
    c.action_ = static_cast<CounterAction>(a);
    for (CrossingRecord* r : {&c.positive_, &c.negative_})
      in >> r->count >> r->mass >> r->time >> r->cumulative_mass;
    return c;
  }

 private:
  explicit PlaneCounter(PolygonWall polygon) : polygon_(std::move(polygon)), action_(CounterAction::count) {}
  PolygonWall polygon_;
  CounterAction action_;
  CrossingRecord positive_, negative_;
};

}  // namespace proppant::dem
