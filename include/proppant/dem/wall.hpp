#pragma once
/// \file
/// Rigid walls for the DEM: an infinite plane (one-sided half-space boundary) and a finite
/// convex planar polygon (two-sided, e.g. a rectangle at any orientation).
///
/// Model: a wall touches a sphere (centre x, radius r) when the distance from x to the closest
/// point c of the wall is below r; the contact normal is (x - c)/|x - c| and the overlap
/// r - |x - c|. For a polygon the closest point lies on the face, an edge or a corner, so a
/// sphere beyond the polygon's edge only meets the edge line or the corner: no phantom contact
/// with the polygon's infinite extension. A plane pushes along its normal whatever the depth.
/// Walls are rigid unless given a material (then E*, G* include it); the engine may translate
/// them with a prescribed velocity (Simulation::add_wall / set_wall_velocity).
/// Reference: the wall treatment of LIGGGHTS `fix wall/gran` (primitive planes and mesh
/// triangles with face/edge/corner contacts), Kloss et al. (2012).
/// Units: m.

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::dem {

namespace detail {
struct WallCheckpoint;
}

/// Where and how deep a wall touches a sphere.
struct WallTouch {
  Vec3 normal = Vec3::UnitZ();  ///< unit normal from the wall to the sphere centre [-]
  double distance = 0;          ///< distance from the centre to the wall's closest point [m]
};

/// Infinite plane through `point` whose `normal` points into the region where spheres live.
class PlaneWall {
 public:
  PlaneWall(const Vec3& point, const Vec3& normal) : point_(point) {
    const double n = normal.norm();
    require_positive("PlaneWall", "|normal|", n);
    normal_ = normal / n;
  }
  const Vec3& point() const { return point_; }
  const Vec3& normal() const { return normal_; }
  /// Signed distance of x from the plane along the normal [m] (negative behind the plane).
  WallTouch closest(const Vec3& x) const { return {normal_, (x - point_).dot(normal_)}; }
  /// Move the plane by d [m].
  void translate(const Vec3& d) { point_ += d; }

 private:
  friend struct detail::WallCheckpoint;
  Vec3 point_;
  Vec3 normal_;
};

/// Finite, convex, planar polygon (vertices in order around its boundary), touched from both sides.
class PolygonWall {
 public:
  /// Vertices must be >= 3, coplanar within `planarity_tolerance` relative to the polygon size,
  /// and form a convex polygon.
  explicit PolygonWall(std::vector<Vec3> vertices, double planarity_tolerance = 1e-9)
      : vertices_(std::move(vertices)) {
    if (vertices_.size() < 3)
      throw_invalid("PolygonWall", "number of vertices", static_cast<double>(vertices_.size()), "[3, inf)");
    Vec3 area = Vec3::Zero();
    for (std::size_t k = 0; k < vertices_.size(); ++k)
      area += vertices_[k].cross(vertices_[(k + 1) % vertices_.size()]);
    const double a = area.norm();
    double size = 0;
    for (const auto& v : vertices_) size = std::max(size, (v - vertices_[0]).norm());
    if (!(a > 1e-12 * size * size) || !(size > 0))
      throw_invalid("PolygonWall", "area", 0.5 * a, "(0, inf) (vertices are collinear or coincide)");
    normal_ = area / a;
    for (const auto& v : vertices_) {
      const double off = (v - vertices_[0]).dot(normal_);
      if (std::abs(off) > planarity_tolerance * size)
        throw_invalid("PolygonWall", "vertex distance from the polygon plane / size", std::abs(off) / size,
                      "[0, planarity_tolerance] (the polygon is not planar)");
    }
    const std::size_t m = vertices_.size();
    for (std::size_t k = 0; k < m; ++k) {
      const Vec3 e0 = vertices_[(k + 1) % m] - vertices_[k];
      const Vec3 e1 = vertices_[(k + 2) % m] - vertices_[(k + 1) % m];
      if (e0.cross(e1).dot(normal_) < -1e-12 * size * size)
        throw_invalid("PolygonWall", "turn direction at vertex", static_cast<double>((k + 1) % m),
                      "convex polygons only (vertices must turn one way)");
    }
  }

  /// Rectangle (or any convex quadrilateral) from its 4 corners in order.
  static PolygonWall rectangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return PolygonWall({a, b, c, d});
  }

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const Vec3& normal() const { return normal_; }

  /// Closest point of the polygon (face, edge or corner) to x.
  Vec3 closest_point(const Vec3& x) const {
    const Vec3 q = x - (x - vertices_[0]).dot(normal_) * normal_;
    const std::size_t m = vertices_.size();
    bool inside = true;
    for (std::size_t k = 0; k < m && inside; ++k) {
      const Vec3& a = vertices_[k];
      const Vec3& b = vertices_[(k + 1) % m];
      inside = (b - a).cross(q - a).dot(normal_) >= 0.0;
    }
    if (inside) return q;
    Vec3 best = vertices_[0];
    double best_d2 = (x - best).squaredNorm();
    for (std::size_t k = 0; k < m; ++k) {
      const Vec3& a = vertices_[k];
      const Vec3 e = vertices_[(k + 1) % m] - a;
      const double t = std::clamp((x - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      const Vec3 c = a + t * e;
      const double d2 = (x - c).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = c;
      }
    }
    return best;
  }

  /// Normal from the closest point to x and the (unsigned) distance [m].
  WallTouch closest(const Vec3& x) const {
    const Vec3 c = closest_point(x);
    const Vec3 v = x - c;
    const double d = v.norm();
    if (d > 0.0) return {v / d, d};
    return {normal_, 0.0};  // centre on the face: push along the face normal
  }

  /// Move the polygon by d [m] (the normal is kept as it was).
  void translate(const Vec3& d) {
    for (auto& v : vertices_) v += d;
  }

 private:
  friend struct detail::WallCheckpoint;
  PolygonWall() = default;
  std::vector<Vec3> vertices_;
  Vec3 normal_;
};

}  // namespace proppant::dem
