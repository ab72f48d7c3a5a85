// General fracture networks: the Figure 7.3 case as a special case of the list builder (same
// mesh and numbers as the dedicated builder it replaced), an inclined crack under a general
// remote stress tensor against plane-strain solutions and rotation invariance, mirror symmetry
// of two natural fractures, a fracture that ends before the HF, and distant fractures.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "proppant/ddm.hpp"

using namespace proppant;
using namespace proppant::ddm;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// The dedicated Figure 7.3 mesher as it was before the general builder (commit 0dcde99),
// kept here as the reference for the special case.
struct Legacy {
  std::vector<RectangularElement> elements;
  std::vector<Index> hydraulic_column, natural_column_plus, natural_column_minus;
  Index size() const { return static_cast<Index>(elements.size()); }
};
Legacy legacy_build(const NaturalFractureCrossing::Params& p) {
  const char* c = "legacy";
  auto count = [&](double length) {
    const double n = std::round(length / p.element_size);
    if (n > 1e5) throw_invalid(c, "length / element_size", n, "[1, 1e5] elements per edge");
    return std::max<Index>(1, static_cast<Index>(n));
  };
  Legacy net;
  const double L1 = p.hydraulic_length_1, L2 = p.hydraulic_length_2, H1 = p.hydraulic_height;
  const Index n1 = count(L1), n2 = count(L2), nz = count(H1);
  const double l1 = L1 / n1, l2 = L2 / n2, hz = H1 / nz;
  const Vec3 ex = Vec3::UnitX(), ez = Vec3::UnitZ();
  for (Index k = 0; k < nz; ++k) {
    const double z = (k + 0.5) * hz;
    for (Index i = 0; i < n1 + n2; ++i) {
      const bool first = i < n1;
      const double x = first ? (i + 0.5) * l1 : L1 + (i - n1 + 0.5) * l2;
      const double a = 0.5 * (first ? l1 : l2);
      if (i == n1 - 1) net.hydraulic_column.push_back(net.size());
      net.elements.push_back(RectangularElement::make(Vec3(x, 0.0, z), ex, ez, a, 0.5 * hz));
    }
  }
  const double th = p.angle_deg * pi / 180.0;
  const Vec3 s(std::cos(th), std::sin(th), 0.0);  // NF strike, +Y side for t > 0
  const Index nh = count(0.5 * p.natural_length), nv = count(p.natural_height);
  const double lh = 0.5 * p.natural_length / nh, hv = p.natural_height / nv;
  const Vec3 x0(L1, 0.0, 0.0);
  for (Index k = 0; k < nv; ++k) {
    const double z = p.natural_offset + (k + 0.5) * hv;
    for (Index side = -1; side <= 1; side += 2) {
      for (Index i = 0; i < nh; ++i) {
        const double t = static_cast<double>(side) * (i + 0.5) * lh;
        if (i == 0) (side > 0 ? net.natural_column_plus : net.natural_column_minus).push_back(net.size());
        net.elements.push_back(
            RectangularElement::make(x0 + t * s + Vec3(0, 0, z), s, ez, 0.5 * lh, 0.5 * hv));
      }
    }
  }
  return net;
}

VecX solve_dense(const MatX& A, const VecX& b) {
  VecX x;
  DenseLuSolver{}.solve(A, b, std::vector<char>(static_cast<std::size_t>(A.rows()), 1), x);
  return x;
}
bool same_element(const RectangularElement& a, const RectangularElement& b) {
  return (a.centre() - b.centre()).norm() <= 1e-12 * (1 + a.centre().norm()) &&
         (a.frame() - b.frame()).cwiseAbs().maxCoeff() <= 1e-14 &&
         std::abs(a.half_length() - b.half_length()) <= 1e-12 * a.half_length() &&
         std::abs(a.half_height() - b.half_height()) <= 1e-12 * a.half_height();
}
}  // namespace

TEST_CASE(
    "The Figure 7.3 case is a two-fracture list for the general builder, with the mesh and widths of "
    "the dedicated builder",
    "[ddm][network][builder]") {
  const ElasticMedium rock(1.06e10, 0.25);
  for (double location : {0.5, 0.3}) {
    NaturalFractureCrossing::Params p;
    p.element_size = p.hydraulic_height / 6;
    p = NaturalFractureCrossing::with_location(p, 152.4, location);
    const FractureNetwork net = NaturalFractureCrossing::build(p);
    const Legacy old = legacy_build(p);
    REQUIRE(net.size() == old.size());
    // Same elements (the NF rows are ordered along the strike now, outward from the HF before).
    for (const auto& e : old.elements) {
      CHECK(std::any_of(net.elements.begin(), net.elements.end(),
                        [&](const RectangularElement& f) { return same_element(e, f); }));
    }
    auto same_columns = [&](const std::vector<Index>& a, const std::vector<Index>& b) {
      REQUIRE(a.size() == b.size());
      for (std::size_t k = 0; k < a.size(); ++k)
        CHECK(same_element(net.elements[static_cast<std::size_t>(a[k])],
                           old.elements[static_cast<std::size_t>(b[k])]));
    };
    same_columns(net.hydraulic_column, old.hydraulic_column);
    same_columns(net.natural_column_plus, old.natural_column_plus);
    same_columns(net.natural_column_minus, old.natural_column_minus);
    // Same widths, constrained and not.
    const RemoteStress remote{1.379e7, 1.40e7, 2.0e7};
    auto widths = [&](const std::vector<RectangularElement>& els, const std::vector<Index>& h,
                      const std::vector<Index>& np, const std::vector<Index>& nm) {
      const VecX b = traction_boundary_condition(els, std::vector<double>(els.size(), 1.413e7), remote);
      const VecX D = solve_dense(assemble_influence_matrix(els, rock), b);
      return std::vector<double>{mid_height_opening(h, D), mid_height_opening(np, D),
                                 mid_height_opening(nm, D)};
    };
    const auto wn =
        widths(net.elements, net.hydraulic_column, net.natural_column_plus, net.natural_column_minus);
    const auto wo =
        widths(old.elements, old.hydraulic_column, old.natural_column_plus, old.natural_column_minus);
    for (int k = 0; k < 3; ++k)
      CHECK_THAT(wn[static_cast<std::size_t>(k)], WithinRel(wo[static_cast<std::size_t>(k)], 1e-10));
    CHECK(net.hydraulic_grid_is_uniform == (location == 0.5));
  }
}

namespace {
// A strip crack, long along its length (L = 4 H), n elements across its height H.
std::vector<RectangularElement> strip(const RectangularFracture& f, int n) {
  return build_fracture_network({f}, {f.height / n, false}).elements;
}
}  // namespace

TEST_CASE(
    "An inclined, dipping crack under a general remote stress tensor: rotation invariance and the "
    "plane-strain solutions of the resolved tractions",
    "[ddm][network][remote]") {
  // Reference: the DDs depend only on the tractions resolved on the crack plane (sigma_n, tau),
  // so (i) the same crack meshed in the X-Z plane under R^T S R gives the same D to round-off,
  // and (ii) a long strip opens as w = 2(1-nu)/G (p - sigma_n) sqrt(c^2 - x^2) (Griffith /
  // Sneddon in plane strain) and slips down the dip as 2(1-nu)/G tau_dip sqrt(c^2 - x^2)
  // (mode II) and along the strike as 2/G tau_strike sqrt(c^2 - x^2) (mode III).
  const ElasticMedium rock(1.0e10, 0.25);
  const double G = 1.0e10, nu = 0.25, H = 10, L = 40;
  const int n = 8;
  Mat3 S;  // compression positive, not principal along X, Y, Z
  S << 20e6, 3e6, -2e6, 3e6, 14e6, 1.5e6, -2e6, 1.5e6, 25e6;
  const RemoteStressTensor remote{S};
  const RectangularFracture f = RectangularFracture::dipping(Vec3(5, -3, 40), 35.0, 60.0, L, H);
  const std::vector<RectangularElement> els = strip(f, n);
  const Vec3 u = els[0].frame().col(0), v = els[0].frame().col(1), nn = els[0].frame().col(2);
  const double sn = nn.dot(S * nn), tau_dip = v.dot(S * nn), tau_strike = u.dot(S * nn);
  const double p = sn + 1e6;
  const VecX b = traction_boundary_condition(els, std::vector<double>(els.size(), p), remote);
  const VecX D = solve_dense(assemble_influence_matrix(els, rock), b);
  // (i) The same crack in the X-Z plane (u -> X, v -> Z, n -> -Y) under R^T S R.
  Mat3 R, R0;
  R << u, v, nn;
  R0 << Vec3::UnitX(), Vec3::UnitZ(), -Vec3::UnitY();
  const Mat3 Q = R * R0.transpose();  // maps the aligned frame onto the inclined one
  const RectangularFracture g{
      Vec3::Zero(), Vec3::UnitX(), Vec3::UnitZ(), L, H, FractureKind::natural, {}, {}};
  const std::vector<RectangularElement> els0 = strip(g, n);
  const RemoteStressTensor remote0{Q.transpose() * S * Q};
  const VecX D0 =
      solve_dense(assemble_influence_matrix(els0, rock),
                  traction_boundary_condition(els0, std::vector<double>(els0.size(), p), remote0));
  CHECK((D - D0).norm() <= 1e-10 * D0.norm());
  // (ii) Mid-length column against plane strain (constant elements: centre error ~0.5/n).
  const Index mid = (static_cast<Index>(els.size()) / n / 2) + static_cast<Index>(els.size()) / n * (n / 2);
  const double x = els[static_cast<std::size_t>(mid)].centre().dot(v) - f.centre.dot(v);
  const double root = std::sqrt(H * H / 4 - x * x);
  const double w_ref = 2 * (1 - nu) / G * (p - sn) * root;
  const double dip_ref = 2 * (1 - nu) / G * tau_dip * root, strike_ref = 2 / G * tau_strike * root;
  const double e_w = -D[3 * mid + 2] / w_ref - 1, e_dip = std::abs(D[3 * mid + 1]) / std::abs(dip_ref) - 1,
               e_strike = std::abs(D[3 * mid]) / std::abs(strike_ref) - 1;
  WARN("inclined strip, n = 8: opening " << e_w << ", dip slip " << e_dip << ", strike slip " << e_strike);
  CHECK(std::abs(e_w) < 0.6 / n);
  CHECK(std::abs(e_dip) < 0.6 / n);
  CHECK(std::abs(e_strike) < 0.6 / n);
  // The tensor is validated.
  Mat3 bad = S;
  bad(0, 1) += 1e3;
  CHECK_THROWS_WITH(RemoteStressTensor{bad}.tensor(), Catch::Contains("RemoteStressTensor: asymmetry"));
  CHECK_THROWS_AS(RemoteStressTensor::from_principal(1, 2, 3, 2 * Mat3::Identity()), InvalidParameter);
  // The axis-aligned form is the special case of the tensor.
  const RemoteStress r3{1.379e7, 1.40e7, 2.0e7};
  CHECK((RemoteStressTensor::rotated(r3, 0.0).tensor() - r3.tensor()).norm() <= 1e-6);
}

TEST_CASE(
    "Two natural fractures mirrored about the HF centre give a mirror-symmetric HF opening, and one that "
    "ends before the HF leaves the HF grid uniform",
    "[ddm][network][builder]") {
  const ElasticMedium rock(1.06e10, 0.25);
  const double L = 120, H = 40, h = H / 6;
  const RectangularFracture hf{
      Vec3(L / 2, 0, H / 2), Vec3::UnitX(), Vec3::UnitZ(), L, H, FractureKind::hydraulic, {}, {}};
  const auto nf1 = RectangularFracture::vertical(Vec3(40, 0, H / 2), 60.0, 20.0, H);
  const auto nf2 = RectangularFracture::vertical(Vec3(80, 0, H / 2), 120.0, 20.0, H);
  const FractureNetwork net = build_fracture_network({hf, nf1, nf2}, {h, true});
  REQUIRE(net.fractures.size() == 3);
  // The HF is cut at X = 40 and 80 (both integer multiples of h here) and each NF at its centre.
  const auto& e = net.fractures[0].length_edges;
  CHECK(std::count_if(e.begin(), e.end(), [&](double x) { return std::abs(x - (40 - L / 2)) < 1e-9; }) == 1);
  CHECK(net.fractures[1].n_length % 2 == 0);
  const VecX b = traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.45e7),
                                             RemoteStress{1.379e7, 1.40e7, 2.0e7});
  const VecX D = solve_dense(assemble_influence_matrix(net.elements, rock), b);
  const MeshedFracture& f0 = net.fractures[0];
  double asym = 0, wmax = 0;
  for (Index k = 0; k < f0.n_height; ++k)
    for (Index i = 0; i < f0.n_length; ++i) {
      const double w1 = -D[3 * f0.element(i, k) + 2], w2 = -D[3 * f0.element(f0.n_length - 1 - i, k) + 2];
      asym = std::max(asym, std::abs(w1 - w2));
      wmax = std::max(wmax, std::abs(w1));
    }
  CHECK(asym <= 1e-9 * wmax);
  // A fracture that ends 2 m before the HF: no cut, the HF grid stays uniform, valid layout.
  const auto nf_short =
      RectangularFracture::vertical(Vec3(60, 2 + 5 * std::sin(pi / 3), H / 2), 60.0, 10.0, H);
  const FractureNetwork apart = build_fracture_network({hf, nf_short}, {h, true});
  CHECK(apart.hydraulic_grid_is_uniform);
  CHECK(apart.fractures[1].n_length == 2);  // 10 m / h rounded, no cut at its centre
  CHECK_NOTHROW(NetworkOperator(apart.elements, apart.grid_nx, apart.grid_ny, rock));
  // Bad input names the fracture and the parameter.
  auto bad = nf1;
  bad.length = 0;
  CHECK_THROWS_WITH(build_fracture_network({hf, bad}, {h, true}),
                    "build_fracture_network: fracture 1: length = 0 is outside (0, inf)");
  bad = nf1;
  bad.height_axis = Vec3(1, 0, 1);
  CHECK_THROWS_WITH(build_fracture_network({hf, bad}, {h, true}), Catch::Contains("fracture 1: cos(angle"));
  CHECK_THROWS_AS(RectangularFracture::dipping(Vec3::Zero(), 0.0, 95.0, 1, 1), InvalidParameter);
}

TEST_CASE("A dipping natural fracture far away does not change the HF width", "[ddm][network][builder]") {
  // Interaction decays like (size / distance)^3: at 50 H1 it is below 1e-4 of the width.
  const ElasticMedium rock(1.06e10, 0.25);
  const double H = 40, h = H / 6;
  const RectangularFracture hf{
      Vec3(60, 0, 20), Vec3::UnitX(), Vec3::UnitZ(), 120, H, FractureKind::hydraulic, {}, {}};
  const auto far = RectangularFracture::dipping(Vec3(60, 50 * H, 20), 30.0, 45.0, 30.0, 20.0);
  const RemoteStress remote{1.379e7, 1.40e7, 2.0e7};
  auto hf_width = [&](const FractureNetwork& net) {
    const VecX b =
        traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.45e7), remote);
    const VecX D = solve_dense(assemble_influence_matrix(net.elements, rock), b);
    return -D[3 * net.fractures[0].element(net.fractures[0].n_length / 2, net.fractures[0].n_height / 2) + 2];
  };
  CHECK_THAT(hf_width(build_fracture_network({hf, far}, {h, true})),
             WithinRel(hf_width(build_fracture_network({hf}, {h, true})), 1e-4));
}
