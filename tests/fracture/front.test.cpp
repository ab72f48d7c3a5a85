// Build step 2 of docs/fracture.md: level set (fast marching), front reconstruction, filling
// fractions and tip-volume integrals of prescribed straight and circular fronts, and the tip
// asymptotes with their inversion.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "proppant/fracture/front.hpp"
#include "proppant/fracture/level_set.hpp"
#include "proppant/fracture/tip_asymptote.hpp"

using namespace proppant;
using namespace proppant::fracture;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Straight front: inside where n.x < c, n = (cos t, sin t). Signed distance n.x - c.
struct Line {
  double t, c;
  double phi(double x, double z) const { return std::cos(t) * x + std::sin(t) * z - c; }
};

// Area of {n.x < c} inside an axis-aligned box by clipping the box polygon (Sutherland-Hodgman),
// independent of the library's inclusion-exclusion.
double clipped_area(const Line& L, double x0, double x1, double z0, double z1) {
  std::vector<Vec2> poly = {Vec2(x0, z0), Vec2(x1, z0), Vec2(x1, z1), Vec2(x0, z1)}, out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 &p = poly[i], &q = poly[(i + 1) % poly.size()];
    const double fp = L.phi(p[0], p[1]), fq = L.phi(q[0], q[1]);
    if (fp <= 0) out.push_back(p);
    if ((fp < 0) != (fq < 0) && fp != fq) out.push_back(p + (q - p) * (fp / (fp - fq)));
  }
  double a = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Vec2 &p = out[i], &q = out[(i + 1) % out.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * std::abs(a);
}

// Integral over a cell of g(s), s the distance behind the line, as int g(s) L(s) ds with L(s) the
// chord of the (convex, clipped) cell polygon at distance s: L is linear between the polygon's
// vertex distances; each piece is integrated by 20-point Gauss-Legendre after s = a + (b - a) t^3
// (which smooths the s^(1/2), s^(2/3) behaviour at the front). Independent of the library's
// inclusion-exclusion closed forms.
template <class G>
double quadrature_over_cell(const Line& L, double x0, double x1, double z0, double z1, const G& g) {
  static const double gx[10] = {
      0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271, 0.6360536807265150,
      0.7463319064601508, 0.8391169718222188, 0.9122344282513259, 0.9639719272779138, 0.9931285991850949};
  static const double gw[10] = {
      0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766, 0.1181945319615184,
      0.1019301198172404, 0.0832767415767048, 0.0626720483341091, 0.0406014298003869, 0.0176140071391521};
  const std::vector<Vec2> box = {Vec2(x0, z0), Vec2(x1, z0), Vec2(x1, z1), Vec2(x0, z1)};
  auto chord = [&](double s) {  // length of {phi = -s} inside the box
    std::vector<Vec2> hits;
    for (std::size_t i = 0; i < 4; ++i) {
      const Vec2 &p = box[i], &q = box[(i + 1) % 4];
      const double fp = L.phi(p[0], p[1]) + s, fq = L.phi(q[0], q[1]) + s;
      if ((fp <= 0) != (fq <= 0)) hits.push_back(p + (q - p) * (fp / (fp - fq)));
    }
    return hits.size() >= 2 ? (hits[0] - hits[1]).norm() : 0.0;
  };
  std::vector<double> cuts = {0.0};
  for (const Vec2& p : box)
    if (L.phi(p[0], p[1]) < 0) cuts.push_back(-L.phi(p[0], p[1]));
  std::sort(cuts.begin(), cuts.end());
  double total = 0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    if (b <= a) continue;
    for (int q = 0; q < 10; ++q)
      for (double sign : {-1.0, 1.0}) {
        const double t = 0.5 * (1.0 + sign * gx[q]);
        const double sv = a + (b - a) * t * t * t, jac = 3.0 * (b - a) * t * t;
        total += 0.5 * gw[q] * jac * g(sv) * chord(sv);
      }
  }
  return total;
}

std::vector<double> exact_level_set(const Mesh& mesh, const Line& L) {
  std::vector<double> phi(static_cast<std::size_t>(mesh.size()));
  for (Index c = 0; c < mesh.size(); ++c) phi[static_cast<std::size_t>(c)] = L.phi(mesh.x(c), mesh.z(c));
  return phi;
}

// Cells whose four vertices are inside (the channel of a prescribed front).
bool fully_inside(const Mesh& mesh, Index c, const std::function<double(double, double)>& phi) {
  for (double sx : {-0.5, 0.5})
    for (double sz : {-0.5, 0.5})
      if (phi(mesh.x(c) + sx * mesh.hx(), mesh.z(c) + sz * mesh.hz()) > 0) return false;
  return true;
}
}  // namespace

TEST_CASE("Fast marching reproduces the signed distance of straight fronts exactly and of a circle to O(h)",
          "[fracture][level_set]") {
  // The march is exact for a linear phi when every cell's upwind neighbours exist: the mesh edge
  // (where an upwind neighbour is missing and the one-sided update overestimates; the simulator
  // re-meshes before the front gets there) is given as data, like the seeds.
  const Mesh mesh(30, 24, -1.0, 2.0, -0.7, 1.7);  // hx = 0.1, hz = 0.1
  auto on_edge = [&](Index c) {
    return mesh.column(c) == 0 || mesh.row(c) == 0 || mesh.column(c) == mesh.nx() - 1 ||
           mesh.row(c) == mesh.nz() - 1;
  };
  for (double deg : {0.0, 17.0, 30.0, 45.0, 90.0, 120.0, 200.0, 301.0}) {
    const Line L{deg * pi / 180.0, 0.13};
    const std::vector<double> exact = exact_level_set(mesh, L);
    std::vector<double> phi(exact.size(), far_distance);
    std::vector<Index> out_seeds, in_seeds;
    std::vector<char> outside(exact.size(), 0), inside(exact.size(), 0);
    for (Index c = 0; c < mesh.size(); ++c) {
      const double e = exact[static_cast<std::size_t>(c)];
      if (e <= 0 || on_edge(c)) out_seeds.push_back(c);
      if (e > -mesh.diagonal() || on_edge(c)) in_seeds.push_back(c);
      if (e <= 0 && e > -mesh.diagonal()) phi[static_cast<std::size_t>(c)] = e;
      if (on_edge(c)) phi[static_cast<std::size_t>(c)] = e;
      if (e > 0 && !on_edge(c)) outside[static_cast<std::size_t>(c)] = 1;
      if (e <= -mesh.diagonal() && !on_edge(c)) inside[static_cast<std::size_t>(c)] = 1;
    }
    march_outward(mesh, phi, out_seeds, outside);
    march_inward(mesh, phi, in_seeds, inside);
    double err = 0;
    for (std::size_t c = 0; c < exact.size(); ++c) err = std::max(err, std::abs(phi[c] - exact[c]));
    INFO("front at " << deg << " deg");
    CHECK(err < 1e-12);
  }
  // A circle of radius 0.6 (6 cells): first-order FMM error stays below a fifth of a cell.
  const Mesh m2(40, 40, -1.0, 1.0, -1.0, 1.0);
  std::vector<double> phi(static_cast<std::size_t>(m2.size()), far_distance);
  std::vector<Index> seeds;
  std::vector<char> outside(phi.size(), 0);
  for (Index c = 0; c < m2.size(); ++c) {
    const double e = std::hypot(m2.x(c), m2.z(c)) - 0.6;
    if (e <= 0 && e > -2 * m2.diagonal()) {
      seeds.push_back(c);
      phi[static_cast<std::size_t>(c)] = e;
    } else if (e > 0) {
      outside[static_cast<std::size_t>(c)] = 1;
    }
  }
  march_outward(m2, phi, seeds, outside);
  double err = 0;
  for (Index c = 0; c < m2.size(); ++c)
    if (outside[static_cast<std::size_t>(c)] && std::hypot(m2.x(c), m2.z(c)) < 0.95)
      err = std::max(err, std::abs(phi[static_cast<std::size_t>(c)] - (std::hypot(m2.x(c), m2.z(c)) - 0.6)));
  WARN("circle FMM max error " << err / m2.hx() << " cells");
  CHECK(err < 0.2 * m2.hx());
}

TEST_CASE("Front reconstruction recovers l, alpha and the filling fraction of straight fronts at any angle",
          "[fracture][front]") {
  const Mesh mesh(20, 20, 0.0, 1.0, 0.0, 0.75);  // rectangular cells, hx = 0.05, hz = 0.0375
  // Angles aligned with the grid, at 45 deg, arbitrary, and a front through cell corners.
  const std::vector<Line> lines = {
      {0.0, 0.512},
      {0.5 * pi, 0.4},
      {0.25 * pi, 0.61},
      {0.3, 0.55},
      {1.2, 0.47},
      {2.5, -0.12},
      {4.0, -0.55},
      {std::atan2(0.05, 0.0375),
       std::cos(std::atan2(0.05, 0.0375)) * 0.5 + std::sin(std::atan2(0.05, 0.0375)) * 0.375}};
  for (const Line& L : lines) {
    INFO("normal angle " << L.t << " rad, c = " << L.c);
    const std::vector<double> phi = exact_level_set(mesh, L);
    auto f = [&](double x, double z) { return L.phi(x, z); };
    std::vector<Index> candidates;
    for (Index c = 0; c < mesh.size(); ++c)
      if (!fully_inside(mesh, c, f) && !mesh.near_boundary(c)) candidates.push_back(c);
    const std::vector<FrontCell> tip = reconstruct_front(mesh, phi, candidates);
    REQUIRE(!tip.empty());
    for (const FrontCell& t : tip) {
      const double x0 = mesh.x(t.cell) - mesh.hx() / 2, z0 = mesh.z(t.cell) - mesh.hz() / 2;
      const double exact_fill = clipped_area(L, x0, x0 + mesh.hx(), z0, z0 + mesh.hz()) / mesh.cell_area();
      CHECK_THAT(t.fill, WithinAbs(exact_fill, 1e-12));
      const auto fr = local_frame(mesh, t);
      CHECK_THAT(t.l, WithinAbs(-L.phi(fr[0], fr[1]), 1e-12));
      // alpha is the normal angle folded into the cell's quadrant.
      const double folded = std::atan2(std::abs(std::sin(L.t)), std::abs(std::cos(L.t)));
      CHECK_THAT(t.alpha, WithinAbs(folded, 1e-9));
      // The front segment's end points lie on the line and on the cell boundary.
      for (const Vec2& p : front_segment(mesh, t)) {
        if (t.fill < 0.9999) CHECK_THAT(L.phi(p[0], p[1]), WithinAbs(0.0, 1e-12));
      }
    }
  }
}

TEST_CASE("Tip-cell volumes under the K and M asymptotes equal the quadrature of the asymptotic width",
          "[fracture][front][tip]") {
  // Closed forms (front.hpp, tip_asymptote.hpp): K: T = (4/15) m (K'/E') d^(5/2); M (n = 1):
  // T = 0.70815 (V mu'/E')^(1/3) m d^(8/3). Reference: the chord-length quadrature of w(s) over
  // the clipped cell (quadrature_over_cell above, accurate to ~1e-10).
  const Mesh mesh(10, 10, 0.0, 1.0, 0.0, 1.0);
  const TipRegime r{4e10, 1e6, 0.012, 0.0, 1.0};
  const double V = 0.3;
  for (const Line& L : std::vector<Line>{{0.35, 0.52}, {0.0, 0.533}, {0.5 * pi, 0.471}, {0.9, 0.6}}) {
    const std::vector<double> phi = exact_level_set(mesh, L);
    auto f = [&](double x, double z) { return L.phi(x, z); };
    std::vector<Index> candidates;
    for (Index c = 0; c < mesh.size(); ++c)
      if (!fully_inside(mesh, c, f) && !mesh.near_boundary(c)) candidates.push_back(c);
    for (const FrontCell& t : reconstruct_front(mesh, phi, candidates)) {
      const double x0 = mesh.x(t.cell) - mesh.hx() / 2, z0 = mesh.z(t.cell) - mesh.hz() / 2;
      for (TipAsymptote a : {TipAsymptote::toughness, TipAsymptote::viscosity}) {
        const double num = cell_integral(mesh, t, tip_volume_integrals(a, r, V));
        const double ref = quadrature_over_cell(L, x0, x0 + mesh.hx(), z0, z0 + mesh.hz(),
                                                [&](double s) { return tip_width(a, r, s, V); });
        const double scale = tip_width(a, r, mesh.diagonal(), V) * mesh.cell_area();
        INFO("cell " << t.cell << " l " << t.l << " alpha " << t.alpha << " num " << num << " ref " << ref
                     << " asym " << int(a));
        CHECK(std::abs(num - ref) <= std::max(1e-9 * ref, 1e-12 * scale));
      }
      // U1 in a mixed K-M-Mtilde regime: its delta-power profile (PyFrac's, Dontsov & Peirce 2017)
      // underestimates the volume of the exact U1 width by 1.3-1.5 % here; tolerance 2 %.
      const TipRegime mixed{4e10, 2e6, 0.012, 2e-5, 1.0};
      const double num = cell_integral(mesh, t, tip_volume_integrals(TipAsymptote::universal, mixed, 1e-3));
      const double ref = quadrature_over_cell(L, x0, x0 + mesh.hx(), z0, z0 + mesh.hz(), [&](double s) {
        return tip_width(TipAsymptote::universal, mixed, s, 1e-3);
      });
      CHECK_THAT(num, WithinRel(ref, 0.02));
    }
  }
}

TEST_CASE("A circular front reconstructed from its level set encloses pi R^2 to 0.5 %", "[fracture][front]") {
  const Mesh mesh = Mesh::centred(41, 41, 0.3, 0.3);
  const double R = 0.15;
  std::vector<double> phi(static_cast<std::size_t>(mesh.size()));
  for (Index c = 0; c < mesh.size(); ++c)
    phi[static_cast<std::size_t>(c)] = std::hypot(mesh.x(c), mesh.z(c)) - R;
  auto f = [&](double x, double z) { return std::hypot(x, z) - R; };
  std::vector<Index> channel, candidates;
  for (Index c = 0; c < mesh.size(); ++c) (fully_inside(mesh, c, f) ? channel : candidates).push_back(c);
  const Footprint fp = update_lists(mesh, channel, reconstruct_front(mesh, phi, candidates), phi);
  double area = static_cast<double>(fp.channel.size()) * mesh.cell_area();
  for (const FrontCell& t : fp.tip) area += t.fill * mesh.cell_area();
  CHECK_THAT(area, WithinRel(pi * R * R, 0.005));
  // Every tip cell has a ribbon neighbour; ribbon cells are channel cells.
  CHECK(!fp.ribbon.empty());
  for (Index r : fp.ribbon) CHECK(fp.status[static_cast<std::size_t>(r)] == 1);
}

TEST_CASE("Tip asymptotes invert back to the distance they were evaluated at, in every regime",
          "[fracture][tip]") {
  const double dt = 0.5, s_old = 0.01;
  struct Case {
    TipAsymptote a;
    TipRegime r;
    const char* what;
  };
  const std::vector<Case> cases = {
      {TipAsymptote::toughness, {3.9e10, 1e6 * std::sqrt(32 / pi), 0, 0, 1}, "K"},
      {TipAsymptote::viscosity, {3.9e10, 0, 0.0132, 0, 1}, "M"},
      {TipAsymptote::universal, {3.9e10, 0.5 * std::sqrt(32 / pi), 0.0132, 0, 1}, "U1 near M"},
      {TipAsymptote::universal, {3.9e10, 1e6 * std::sqrt(32 / pi), 0.0132, 0, 1}, "U1 M-K"},
      {TipAsymptote::universal,
       {2.76e10, 1.099e6 * std::sqrt(32 / pi), 0.012, 2 * 3.935e-6, 1},
       "U1 Table 5.1"},
      {TipAsymptote::universal, {3.9e10, 0, 0.0132, 1e-3, 1}, "U1 near Mtilde"},
      {TipAsymptote::power_law, {3.9e10, 1e6, 0.05, 0, 0.5}, "PL n = 0.5"},
  };
  for (const Case& c : cases) {
    for (double s_true : {0.0101, 0.013, 0.03, 0.1}) {
      INFO(c.what << ", s = " << s_true);
      const double V = (s_true - s_old) / dt;
      const double w = tip_width(c.a, c.r, s_true, V);
      REQUIRE(std::isfinite(w));
      const TipInversion inv = invert_tip_asymptote(c.a, c.r, w, s_old, dt, 1.0);
      REQUIRE(inv.ok);
      CHECK(!inv.stagnant);
      if (c.a == TipAsymptote::toughness) {
        CHECK_THAT(inv.distance, WithinRel(std::max(s_true, s_old), 1e-9));
      } else {
        CHECK_THAT(inv.distance, WithinRel(s_true, 1e-8));
      }
    }
  }
  // Limits of U1: exactly M without toughness and leak-off, exactly K without viscosity,
  // and the Mtilde asymptote beta_mt (2 C' V^(1/2) mu'/E')^(1/4) s^(5/8) when leak-off dominates.
  const TipRegime m{3.9e10, 0, 0.0132, 0, 1};
  CHECK_THAT(tip_width(TipAsymptote::universal, m, 0.02, 0.1),
             WithinRel(tip_width(TipAsymptote::viscosity, m, 0.02, 0.1), 1e-9));
  const TipRegime mt{3.9e10, 0, 0.0132, 1e-2, 1};
  const double wmt = 4.0 / std::pow(15.0 * (std::sqrt(2.0) - 1.0), 0.25) *
                     std::pow(2 * 1e-2 * std::sqrt(1e-4) * 0.0132 / 3.9e10, 0.25) * std::pow(0.02, 0.625);
  CHECK_THAT(tip_width(TipAsymptote::universal, mt, 0.02, 1e-4), WithinRel(wmt, 0.02));
  // A ribbon width below the toughness width is stagnant: the front stays.
  const TipRegime k{3.9e10, 1e6, 0.0132, 0, 1};
  const TipInversion st =
      invert_tip_asymptote(TipAsymptote::universal, k, 0.5 * 1e6 / 3.9e10 * std::sqrt(s_old), s_old, dt, 1.0);
  CHECK(st.stagnant);
  CHECK(st.distance == s_old);
}
