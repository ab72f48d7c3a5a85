#pragma once
/// \file
/// General fracture networks: a list of planar rectangular fractures (hydraulic or natural,
/// vertical, dipping, crossing or ending before one another) meshed into rectangular
/// displacement-discontinuity elements.
///
/// Each fracture is a rectangle: centre c, unit axes u (length) and v (height, orthogonal to
/// u), total length L and height H. Its length is split at the `length_cuts` (offsets from c
/// along u) and its height at the `height_cuts`, and each piece into max(1, round(piece / h))
/// equal elements, so that an element edge lies on every cut. With `cut_at_intersections`
/// the builder adds the cuts itself wherever another fracture meets this one along a line
/// parallel to one of its axes (a vertical natural fracture crossing or ending on a vertical
/// hydraulic fracture): then no element straddles the junction. A junction line oblique to
/// both axes (a dipping fracture meeting a vertical one) is not cut: elements cross it, which
/// is valid as long as no element centre lies on another element (checked at assembly).
/// Element (i, k) of fracture f (i along the length, k along the height) is
/// `fractures[f].first + i + n_length k`. Units: [m], angles [deg].

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/rectangular_element.hpp"

namespace proppant::ddm {

/// Which fracture an element belongs to.
enum class FractureKind { hydraulic, natural };

/// One planar rectangular fracture of a network.
struct RectangularFracture {
  Vec3 centre = Vec3::Zero();        ///< [m]
  Vec3 length_axis = Vec3::UnitX();  ///< u, along the length (any norm > 0)
  Vec3 height_axis = Vec3::UnitZ();  ///< v, along the height, orthogonal to u
  double length = 10.0;              ///< L, total extent along u [m]
  double height = 10.0;              ///< H, total extent along v [m]
  FractureKind kind = FractureKind::natural;
  std::vector<double> length_cuts;  ///< element edges along u, offsets from the centre [m]
  std::vector<double> height_cuts;  ///< element edges along v, offsets from the centre [m]

  /// A vertical fracture striking at `strike_deg` from X towards Y (height along Z).
  static RectangularFracture vertical(const Vec3& centre, double strike_deg, double length, double height,
                                      FractureKind kind = FractureKind::natural) {
    require_finite("RectangularFracture", "strike_deg", strike_deg);
    const double t = strike_deg * pi / 180;
    return {centre, Vec3(std::cos(t), std::sin(t), 0.0), Vec3::UnitZ(), length, height, kind, {}, {}};
  }
  /// A fracture striking at `strike_deg` (from X towards Y) and dipping at `dip_deg` in [0, 90]
  /// (90: vertical); length along the strike, height down the dip.
  static RectangularFracture dipping(const Vec3& centre, double strike_deg, double dip_deg, double length,
                                     double height, FractureKind kind = FractureKind::natural) {
    require_finite("RectangularFracture", "strike_deg", strike_deg);
    require_in_range("RectangularFracture", "dip_deg", dip_deg, 0.0, 90.0);
    const double t = strike_deg * pi / 180, d = dip_deg * pi / 180;
    const Vec3 s(std::cos(t), std::sin(t), 0.0);
    const Vec3 horizontal_dip(std::sin(t), -std::cos(t), 0.0);  // right of the strike
    return {centre, s, std::cos(d) * horizontal_dip - std::sin(d) * Vec3::UnitZ(), length, height, kind,
            {},     {}};
  }
};

/// How to mesh a network.
struct NetworkMeshParams {
  double element_size = 60.96 / 20;  ///< h, target element edge [m]
  bool cut_at_intersections = true;  ///< add element edges on junction lines parallel to an axis
};

/// One meshed fracture: its elements and edges.
struct MeshedFracture {
  Index first = 0;                   ///< index of element (0, 0)
  Index n_length = 0, n_height = 0;  ///< elements along u and v
  FractureKind kind = FractureKind::natural;
  std::vector<double> length_edges;  ///< n_length + 1 offsets from the centre [m]
  std::vector<double> height_edges;  ///< n_height + 1 offsets from the centre [m]
  Index element(Index i, Index k) const { return first + i + n_length * k; }
  Index size() const { return n_length * n_height; }
};

/// Meshed network with bookkeeping for the quantities of section 7.3.
struct FractureNetwork {
  std::vector<RectangularElement> elements;
  std::vector<FractureKind> kind;           ///< per element
  std::vector<MeshedFracture> fractures;    ///< in the order given
  std::vector<Index> hydraulic_column;      ///< Figure 7.3 only: HF column at X = L1 - a, bottom to top
  std::vector<Index> natural_column_plus;   ///< Figure 7.3 only: NF column next to the HF, +Y side
  std::vector<Index> natural_column_minus;  ///< Figure 7.3 only: NF column next to the HF, -Y side
  /// The first fracture's elements are the first grid_nx * grid_ny ones, row by row; when they
  /// are all equal they form a uniform grid for NetworkOperator.
  Index grid_nx = 0, grid_ny = 0;
  bool hydraulic_grid_is_uniform = false;

  Index size() const { return static_cast<Index>(elements.size()); }
  /// Elements of the natural fractures (may close in the non-penetration solve).
  std::vector<char> natural_mask() const {
    std::vector<char> m(kind.size());
    for (std::size_t i = 0; i < kind.size(); ++i) m[i] = kind[i] == FractureKind::natural;
    return m;
  }
};

namespace detail {
// Parameter t of the line p0 + t d inside the rectangle (c, u, v, L, H): [lo, hi] (lo > hi: none).
inline void clip_line(const Vec3& p0, const Vec3& d, const Vec3& c, const Vec3& u, const Vec3& v, double L,
                      double H, double& lo, double& hi) {
  const Vec3 axes[2] = {u, v};
  const double half[2] = {L / 2, H / 2};
  for (int k = 0; k < 2; ++k) {
    const double x0 = axes[k].dot(p0 - c), dx = axes[k].dot(d);
    if (std::abs(dx) < 1e-14) {
      if (std::abs(x0) > half[k] * (1 + 1e-12)) hi = lo - 1;
      continue;
    }
    double t1 = (-half[k] - x0) / dx, t2 = (half[k] - x0) / dx;
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
  }
}

// Add to `a` the cuts where `b` meets it along a line parallel to one of a's axes.
inline void junction_cuts(const RectangularFracture& a, const Vec3& ua, const Vec3& va,
                          const RectangularFracture& b, const Vec3& ub, const Vec3& vb,
                          std::vector<double>& length_cuts, std::vector<double>& height_cuts) {
  const Vec3 na = ua.cross(va), nb = ub.cross(vb);
  Vec3 d = na.cross(nb);
  if (d.norm() < 1e-9) return;  // parallel planes
  d.normalize();
  const bool along_v = std::abs(std::abs(d.dot(va)) - 1) < 1e-9,
             along_u = std::abs(std::abs(d.dot(ua)) - 1) < 1e-9;
  if (!along_u && !along_v) return;
  const Vec3 w = along_v ? ua : va;  // in a's plane, across the line
  const double den = nb.dot(w);
  if (std::abs(den) < 1e-14) return;
  const double offset = -nb.dot(a.centre - b.centre) / den;  // the line is a.centre + offset w + t d
  const Vec3 p0 = a.centre + offset * w;
  double lo = -1e300, hi = 1e300;
  clip_line(p0, d, a.centre, ua, va, a.length, a.height, lo, hi);
  clip_line(p0, d, b.centre, ub, vb, b.length, b.height, lo, hi);
  const double size = std::max({a.length, a.height, b.length, b.height});
  if (hi - lo <= 1e-9 * size) return;  // they do not meet along a segment
  (along_v ? length_cuts : height_cuts).push_back(offset);
}

inline std::vector<double> mesh_edges(double extent, std::vector<double> cuts, double h, const char* what) {
  std::vector<double> bounds{-extent / 2};
  std::sort(cuts.begin(), cuts.end());
  for (double c : cuts) {
    require_finite("build_fracture_network", what, c);
    if (std::abs(c) > extent / 2) throw_invalid("build_fracture_network", what, c, "[-extent/2, extent/2]");
    if (c - bounds.back() > 1e-9 * extent && extent / 2 - c > 1e-9 * extent) bounds.push_back(c);
  }
  bounds.push_back(extent / 2);
  std::vector<double> edges{bounds.front()};
  for (std::size_t s = 0; s + 1 < bounds.size(); ++s) {
    const double piece = bounds[s + 1] - bounds[s];
    // + 1e-9: a piece of exactly k + 1/2 elements that round-off put just below stays k + 1.
    const double n = std::round(piece / h + 1e-9);
    if (n > 1e5) throw_invalid("build_fracture_network", "piece / element_size", n, "[1, 1e5] elements");
    const Index m = std::max<Index>(1, static_cast<Index>(n));
    for (Index i = 1; i < m; ++i) edges.push_back(bounds[s] + piece * static_cast<double>(i) / m);
    edges.push_back(bounds[s + 1]);
  }
  return edges;
}
}  // namespace detail

/// Mesh a list of fractures. Throws InvalidParameter naming the fracture and the parameter.
inline FractureNetwork build_fracture_network(const std::vector<RectangularFracture>& fractures,
                                              const NetworkMeshParams& mesh = {}) {
  const char* c = "build_fracture_network";
  require_positive(c, "element_size", mesh.element_size);
  if (fractures.empty())
    throw InvalidParameter("build_fracture_network: number of fractures = 0 is outside [1, inf)");
  std::vector<Vec3> us, vs;
  for (std::size_t f = 0; f < fractures.size(); ++f) {
    const auto& fr = fractures[f];
    const std::string who = "build_fracture_network: fracture " + std::to_string(f);
    for (int k = 0; k < 3; ++k) {
      require_finite(who, "centre", fr.centre[k]);
      require_finite(who, "length_axis", fr.length_axis[k]);
      require_finite(who, "height_axis", fr.height_axis[k]);
    }
    require_positive(who, "length", fr.length);
    require_positive(who, "height", fr.height);
    require_positive(who, "|length_axis|", fr.length_axis.norm());
    require_positive(who, "|height_axis|", fr.height_axis.norm());
    const Vec3 u = fr.length_axis.normalized(), v = fr.height_axis.normalized();
    const double cs = u.dot(v);
    if (std::abs(cs) > 1e-10)
      throw_invalid(who, "cos(angle between length_axis and height_axis)", cs, "[-1e-10, 1e-10]");
    us.push_back(u);
    vs.push_back((v - cs * u).normalized());
  }
  FractureNetwork net;
  for (std::size_t f = 0; f < fractures.size(); ++f) {
    const auto& fr = fractures[f];
    std::vector<double> lc = fr.length_cuts, hc = fr.height_cuts;
    if (mesh.cut_at_intersections) {
      for (std::size_t g = 0; g < fractures.size(); ++g)
        if (g != f) detail::junction_cuts(fr, us[f], vs[f], fractures[g], us[g], vs[g], lc, hc);
    }
    MeshedFracture m;
    m.first = net.size();
    m.kind = fr.kind;
    m.length_edges = detail::mesh_edges(fr.length, lc, mesh.element_size, "length_cuts");
    m.height_edges = detail::mesh_edges(fr.height, hc, mesh.element_size, "height_cuts");
    m.n_length = static_cast<Index>(m.length_edges.size()) - 1;
    m.n_height = static_cast<Index>(m.height_edges.size()) - 1;
    if (static_cast<double>(net.size()) + static_cast<double>(m.size()) > 1e6)
      throw_invalid(c, "number of elements", static_cast<double>(net.size() + m.size()), "[1, 1e6]");
    for (Index k = 0; k < m.n_height; ++k) {
      const auto y0 = m.height_edges[static_cast<std::size_t>(k)],
                 y1 = m.height_edges[static_cast<std::size_t>(k + 1)];
      for (Index i = 0; i < m.n_length; ++i) {
        const auto x0 = m.length_edges[static_cast<std::size_t>(i)],
                   x1 = m.length_edges[static_cast<std::size_t>(i + 1)];
        net.elements.push_back(
            RectangularElement::make(fr.centre + 0.5 * (x0 + x1) * us[f] + 0.5 * (y0 + y1) * vs[f], us[f],
                                     vs[f], 0.5 * (x1 - x0), 0.5 * (y1 - y0)));
        net.kind.push_back(fr.kind);
      }
    }
    net.fractures.push_back(std::move(m));
  }
  const MeshedFracture& f0 = net.fractures.front();
  net.grid_nx = f0.n_length;
  net.grid_ny = f0.n_height;
  const auto& e0 = net.elements.front();
  net.hydraulic_grid_is_uniform = true;
  for (Index k = 0; k < f0.size(); ++k) {
    const auto& e = net.elements[static_cast<std::size_t>(k)];
    net.hydraulic_grid_is_uniform =
        net.hydraulic_grid_is_uniform &&
        std::abs(e.half_length() - e0.half_length()) <= 1e-12 * e0.half_length() &&
        std::abs(e.half_height() - e0.half_height()) <= 1e-12 * e0.half_height();
  }
  return net;
}

}  // namespace proppant::ddm
