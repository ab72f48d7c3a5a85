// Build step 1 of docs/fracture.md: static elasticity (5.3) on the FFT operator with sub-cell
// footprints and the filling-fraction correction, against Sneddon's penny-shaped crack.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "proppant/fracture/elasticity.hpp"

using namespace proppant;
using namespace proppant::fracture;
using Catch::Matchers::WithinRel;

namespace {
// Area of the disc x^2 + z^2 < R^2 inside [x0, x1] x [z0, z1]: the chord length in z integrated
// over x, piecewise by 20-point Gauss-Legendre between the kinks (independent of the library).
double disc_rectangle_area(double R, double x0, double x1, double z0, double z1) {
  static const double gx[10] = {
      0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271, 0.6360536807265150,
      0.7463319064601508, 0.8391169718222188, 0.9122344282513259, 0.9639719272779138, 0.9931285991850949};
  static const double gw[10] = {
      0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766, 0.1181945319615184,
      0.1019301198172404, 0.0832767415767048, 0.0626720483341091, 0.0406014298003869, 0.0176140071391521};
  auto chord = [&](double x) {
    if (std::abs(x) >= R) return 0.0;
    const double s = std::sqrt(R * R - x * x);
    return std::max(0.0, std::min(z1, s) - std::max(z0, -s));
  };
  std::vector<double> cuts = {x0, x1};
  for (double z : {z0, z1}) {
    if (std::abs(z) < R) {
      const double xs = std::sqrt(R * R - z * z);
      cuts.push_back(xs);
      cuts.push_back(-xs);
    }
  }
  cuts.push_back(R);
  cuts.push_back(-R);
  std::sort(cuts.begin(), cuts.end());
  double area = 0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = std::max(cuts[k], x0), b = std::min(cuts[k + 1], x1);
    if (b <= a) continue;
    const double m = 0.5 * (a + b), h = 0.5 * (b - a);
    for (int q = 0; q < 10; ++q) area += h * gw[q] * (chord(m + h * gx[q]) + chord(m - h * gx[q]));
  }
  return area;
}

struct PennyResult {
  double volume_ratio, centre_ratio;
};

// Penny of radius R centred at (d, d) on a mesh with 2R/h = cells_per_diameter.
PennyResult penny(int cells_per_diameter, double offset_in_cells, bool corrected) {
  const double E = 3.3e10, nu = 0.4, p = 1e6, R = 1.0;
  const double h = 2 * R / cells_per_diameter;
  const Index n = cells_per_diameter + 6;
  const double d = offset_in_cells * h;
  // Cell centres at (i - n/2 + 1/2) h for even n; shift so that a centre sits at the origin.
  const Mesh mesh(n, n, -0.5 * h * n - 0.5 * h, 0.5 * h * n - 0.5 * h, -0.5 * h * n - 0.5 * h,
                  0.5 * h * n - 0.5 * h);
  const Elasticity el(mesh, E, nu);
  const double Ep = el.plane_strain_modulus();
  std::vector<char> active(static_cast<std::size_t>(mesh.size()), 0);
  VecX fill = VecX::Zero(mesh.size()), pn = VecX::Zero(mesh.size());
  for (Index c = 0; c < mesh.size(); ++c) {
    const double x = mesh.x(c) - d, z = mesh.z(c) - d;
    const double F = disc_rectangle_area(R, x - h / 2, x + h / 2, z - h / 2, z + h / 2) / (h * h);
    const bool on = corrected ? F > 1e-12 : (x * x + z * z < R * R);
    if (!on) continue;
    active[static_cast<std::size_t>(c)] = 1;
    fill[c] = corrected && F < 1 - 1e-9 ? F : 1.0;
    pn[c] = p;
  }
  const VecX w = static_width(el, active, fill, pn);
  double V = w.sum() * h * h;
  const Index centre = mesh.locate(d + 1e-9, d + 1e-9);
  const double rc = std::hypot(mesh.x(centre) - d, mesh.z(centre) - d);
  const double w_exact = 8.0 / pi * p * std::sqrt(R * R - rc * rc) / Ep;
  const double V_exact = 16.0 * p * R * R * R / (3.0 * Ep);
  return {V / V_exact, w[centre] / w_exact};
}
}  // namespace

TEST_CASE("Fracture elasticity: the self-influence of a square cell is sqrt(2) E' / (pi h)",
          "[fracture][elasticity]") {
  const Mesh mesh = Mesh::centred(25, 25, 0.3, 0.3);
  const Elasticity el(mesh, 3.3e10, 0.4);
  const double Ep = 3.3e10 / (1 - 0.16);
  CHECK_THAT(el.self(), WithinRel(std::sqrt(2.0) * Ep / (pi * mesh.hx()), 1e-12));
  // Far field of a point DD: C(dx, 0) -> (E'/(8 pi)) h^2 / r^3 (Crouch & Starfield's 1/r^3 decay).
  CHECK_THAT(el.entry(12, 0),
             WithinRel(-Ep / (8 * pi) * std::pow(mesh.hx(), 2) / std::pow(12 * mesh.hx(), 3), 0.01));
  CHECK_THROWS_WITH(Elasticity(mesh, 3.3e10, 0.5),
                    "fracture::Elasticity: poisson_ratio = 0.5 is outside [0, 0.5)");
}

TEST_CASE(
    "Penny-shaped crack with sub-cell footprint: filling-fraction correction gives w(0) and V within 1 %",
    "[fracture][elasticity][verification]") {
  // Reference: Sneddon (1946), w(r) = (8/pi) p sqrt(R^2 - r^2) / E', V = 16 p R^3 / (3 E').
  // Tolerance 1 %: the corrected discretisation measured 0.2-0.9 % at 20 cells per diameter for
  // three grid offsets (docs/fracture.md); the staircase footprint (cells with centre inside,
  // uncorrected) is shown for contrast and errs by several per cent in volume.
  for (double offset : {0.0, 0.25, 0.5}) {
    const PennyResult c = penny(20, offset, true);
    const PennyResult s = penny(20, offset, false);
    WARN("offset " << offset << " cells: corrected V/V_exact = " << c.volume_ratio
                   << ", w0/w0_exact = " << c.centre_ratio << "; staircase V/V_exact = " << s.volume_ratio
                   << ", w0/w0_exact = " << s.centre_ratio);
    CHECK(std::abs(c.volume_ratio - 1) < 0.01);
    CHECK(std::abs(c.centre_ratio - 1) < 0.01);
  }
}
