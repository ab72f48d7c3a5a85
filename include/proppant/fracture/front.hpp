#pragma once
/// \file
/// Front reconstruction from the level set (Peirce & Detournay 2008, CMAME 197:2858; the ILSA of
/// PyFrac 1.1.1, level_set.py: reconstruct_front, UpdateLists), cell integrals over the part of a
/// cell behind a straight front, and the cell lists (channel, tip, ribbon).
///
/// A cell not in the channel is a tip cell when its zero vertex (the corner towards the inside,
/// between its two inner neighbours) is inside: with a = min(phi_left, phi_right) and
/// b = min(phi_bottom, phi_top), l = -(a + b) / 2 >= 0 is the distance from that vertex to the
/// front. In the cell's local frame (zero vertex at the origin, axes pointing outward) the front
/// is x cos(alpha) + z sin(alpha) = l, and b - a = hx cos(alpha) - hz sin(alpha) gives alpha in
/// closed form (alpha = acos((b - a) / d) - atan2(hz, hx), d the cell diagonal; clamped to
/// [0, pi/2]).
///
/// Cell integrals. For any profile f(s) of the distance s behind the front, the integral over the
/// cell is T(l) - T(l - hz sin) - T(l - hx cos) + T(l - hx cos - hz sin), T(d) = m int_0^d (d - s)
/// f(s) ds the integral over the right triangle cut off by a front at distance d, m =
/// 1/(sin cos) (zero for d <= 0). Where the front is parallel to an axis the strip form
/// h (A(l) - A(l - h)), A(d) = int_0^d f, is used. The filling fraction is f = 1.
/// Units: m.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/fracture/level_set.hpp"
#include "proppant/fracture/mesh.hpp"

namespace proppant::fracture {

/// One cell cut by the front.
struct FrontCell {
  Index cell = -1;
  double l = 0;         ///< distance from the zero vertex to the front [m]
  double alpha = 0;     ///< angle of the outward front normal from the x axis, in the cell's quadrant [rad]
  int zero_vertex = 0;  ///< 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left
  double fill = 0;      ///< filling fraction [-]
};

/// The profile integrals a cell integral needs: T(d) over the triangle of a front at distance d
/// (for an inclined front, m = 1/(sin cos) given) and A(d) = int_0^d f (parallel front).
struct ProfileIntegrals {
  std::function<double(double d, double m)> triangle;
  std::function<double(double d)> strip;
};

namespace detail {
inline double level(const std::vector<double>& phi, Index c) {
  return c < 0 ? far_distance : phi[static_cast<std::size_t>(c)];
}
}  // namespace detail

/// The zero vertex of a cell from the level set of its neighbours.
inline int zero_vertex(const Mesh& mesh, const std::vector<double>& phi, Index c) {
  const auto nb = mesh.neighbours(c);
  const bool leftward = detail::level(phi, nb[0]) <= detail::level(phi, nb[1]);
  const bool downward = detail::level(phi, nb[2]) <= detail::level(phi, nb[3]);
  if (leftward) return downward ? 0 : 3;
  return downward ? 1 : 2;
}

/// Integral over a cell of a profile of the distance behind a straight front.
inline double cell_integral(const Mesh& mesh, const FrontCell& f, const ProfileIntegrals& p) {
  const double hx = mesh.hx(), hz = mesh.hz(), c = std::cos(f.alpha), s = std::sin(f.alpha);
  auto strip = [&](double d) { return d > 0 ? p.strip(d) : 0.0; };
  if (hz * s <= 1e-9 * hx) return hz * (strip(f.l) - strip(f.l - hx));  // normal along x
  if (hx * c <= 1e-9 * hz) return hx * (strip(f.l) - strip(f.l - hz));  // normal along z
  const double m = 1.0 / (s * c);
  auto tri = [&](double d) { return d > 0 ? p.triangle(d, m) : 0.0; };
  return tri(f.l) - tri(f.l - hz * s) - tri(f.l - hx * c) + tri(f.l - hx * c - hz * s);
}

/// The area behind the front in a cell [m^2].
inline double cell_area_inside(const Mesh& mesh, const FrontCell& f) {
  return cell_integral(mesh, f,
                       {[](double d, double m) { return 0.5 * m * d * d; }, [](double d) { return d; }});
}

/// Tip cells among the candidates (cells that are not channel cells), with l, alpha, zero vertex
/// and filling fraction (clipped to [0, 1]).
inline std::vector<FrontCell> reconstruct_front(const Mesh& mesh, const std::vector<double>& phi,
                                                const std::vector<Index>& candidates) {
  std::vector<FrontCell> out;
  const double hx = mesh.hx(), hz = mesh.hz(), diag = mesh.diagonal(), psi = std::atan2(hz, hx);
  for (Index c : candidates) {
    const auto nb = mesh.neighbours(c);
    const double a = std::min(detail::level(phi, nb[0]), detail::level(phi, nb[1]));
    const double b = std::min(detail::level(phi, nb[2]), detail::level(phi, nb[3]));
    if (a >= far_distance || b >= far_distance) continue;
    const double l = -0.5 * (a + b);
    if (!(l >= 0.0)) continue;
    const double delta = std::clamp(b - a, -hz, hx);
    FrontCell f;
    f.cell = c;
    f.l = l;
    f.alpha = std::clamp(std::acos(std::clamp(delta / diag, -1.0, 1.0)) - psi, 0.0, 0.5 * pi);
    f.zero_vertex = zero_vertex(mesh, phi, c);
    f.fill = std::clamp(cell_area_inside(mesh, f) / mesh.cell_area(), 0.0, 1.0);
    out.push_back(f);
  }
  return out;
}

/// Global coordinates of the zero vertex and the signs of the local axes of a front cell.
inline std::array<double, 4> local_frame(const Mesh& mesh, const FrontCell& f) {
  const double sx = (f.zero_vertex == 0 || f.zero_vertex == 3) ? 1.0 : -1.0;
  const double sz = (f.zero_vertex == 0 || f.zero_vertex == 1) ? 1.0 : -1.0;
  return {mesh.x(f.cell) - 0.5 * sx * mesh.hx(), mesh.z(f.cell) - 0.5 * sz * mesh.hz(), sx, sz};
}

/// The two points where the front crosses the edges of its cell (global coordinates). A front
/// beyond the far corner (fully traversed cell) returns the far corner twice.
inline std::array<Vec2, 2> front_segment(const Mesh& mesh, const FrontCell& f) {
  const auto [x0, z0, sx, sz] = local_frame(mesh, f);
  const double hx = mesh.hx(), hz = mesh.hz(), c = std::cos(f.alpha), s = std::sin(f.alpha);
  std::vector<Vec2> pts;
  auto add = [&](double x, double z) {
    if (x >= -1e-12 * hx && x <= hx * (1 + 1e-12) && z >= -1e-12 * hz && z <= hz * (1 + 1e-12))
      pts.push_back(Vec2(std::clamp(x, 0.0, hx), std::clamp(z, 0.0, hz)));
  };
  if (c > 1e-12) {
    add(f.l / c, 0.0);
    add((f.l - hz * s) / c, hz);
  }
  if (s > 1e-12) {
    add(0.0, f.l / s);
    add(hx, (f.l - hx * c) / s);
  }
  if (pts.empty()) pts.push_back(Vec2(hx, hz));
  Vec2 p0 = pts.front(), p1 = pts.front();
  for (const Vec2& p : pts)
    if ((p - p0).norm() > (p1 - p0).norm()) p1 = p;
  auto global = [&](const Vec2& p) { return Vec2(x0 + sx * p[0], z0 + sz * p[1]); };
  return {global(p0), global(p1)};
}

/// Cell lists of a footprint (PyFrac's UpdateLists): tip cells with fill > 0.9999 join the
/// channel; the ribbon is, for each tip cell, its inner neighbour in x and in z that is not a tip
/// cell.
struct Footprint {
  std::vector<Index> channel;        ///< fully open cells
  std::vector<FrontCell> tip;        ///< cells cut by the front
  std::vector<Index> ribbon;         ///< channel cells next to the tip, where the asymptote is inverted
  std::vector<char> status;          ///< per cell: 0 outside, 1 channel, 2 tip
  std::vector<Index> newly_channel;  ///< tip candidates that were fully traversed (join the channel now)
  std::vector<FrontCell> traversed;  ///< the same cells with their front data (for arrival times)

  std::vector<Index> crack() const {
    std::vector<Index> c = channel;
    for (const auto& t : tip) c.push_back(t.cell);
    return c;
  }
};

inline Footprint update_lists(const Mesh& mesh, const std::vector<Index>& old_channel,
                              const std::vector<FrontCell>& new_tip, const std::vector<double>& phi) {
  Footprint fp;
  fp.status.assign(static_cast<std::size_t>(mesh.size()), 0);
  fp.channel = old_channel;
  for (Index c : old_channel) fp.status[static_cast<std::size_t>(c)] = 1;
  for (const FrontCell& f : new_tip) {
    if (f.fill > 0.9999) {
      fp.channel.push_back(f.cell);
      fp.newly_channel.push_back(f.cell);
      fp.traversed.push_back(f);
      fp.status[static_cast<std::size_t>(f.cell)] = 1;
    } else {
      fp.tip.push_back(f);
      fp.status[static_cast<std::size_t>(f.cell)] = 2;
    }
  }
  std::vector<char> in_ribbon(static_cast<std::size_t>(mesh.size()), 0);
  for (const FrontCell& f : fp.tip) {
    const auto nb = mesh.neighbours(f.cell);
    const Index ix = detail::level(phi, nb[0]) <= detail::level(phi, nb[1]) ? nb[0] : nb[1];
    const Index iz = detail::level(phi, nb[2]) <= detail::level(phi, nb[3]) ? nb[2] : nb[3];
    for (Index r : {ix, iz}) {
      if (r < 0 || fp.status[static_cast<std::size_t>(r)] != 1 || in_ribbon[static_cast<std::size_t>(r)])
        continue;
      in_ribbon[static_cast<std::size_t>(r)] = 1;
      fp.ribbon.push_back(r);
    }
  }
  std::sort(fp.ribbon.begin(), fp.ribbon.end());
  return fp;
}

}  // namespace proppant::fracture
