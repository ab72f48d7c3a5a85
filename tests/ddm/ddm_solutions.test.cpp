// Solutions of the 3D DDM: Sneddon & Elliot (7.8)-(7.9), the penny-shaped crack, the network
// of Figure 7.3, the non-penetration solve, solver agreement and input validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "proppant/core/rng.hpp"
#include "proppant/ddm.hpp"

using namespace proppant;
using namespace proppant::ddm;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Section 7.2.2: H = 10 m, L = 100 m, G = 1.06e10 Pa, nu = 0.3, p_net = 3.447e6 Pa.
struct SneddonRun {
  double centre_error;   // w at the element nearest mid-height / (7.8) there - 1
  double section_error;  // RMS over the mid-length column of (w - W) / W_max
};
SneddonRun sneddon(int n) {
  const double H = 10, L = 100, G = 1.06e10, nu = 0.3, p = 3.447e6, h = H / n;
  const ElasticMedium rock(G, nu);
  const CoplanarGrid grid{static_cast<Index>(std::lround(L / h)), n, h / 2, h / 2};
  const CoplanarOperator op(grid, rock);
  const CoplanarOpeningSystem sys{&op, std::vector<char>(static_cast<std::size_t>(grid.size()), 1)};
  const VecX rhs = VecX::Constant(grid.size(), -p);  // induced normal traction -(p - sigma_n)
  VecX d3;
  const GmresResult res =
      gmres(sys, rhs, d3, GmresParams{1e-12, 100, 5000}, JacobiPreconditioner(sys.diagonal()));
  REQUIRE(res.converged);
  const double wmax = (1 - nu) / G * H * p;  // (7.9)
  const Index ic = grid.nx / 2;              // mid-length: columns ic-1 and ic are symmetric
  double sq = 0;
  for (Index j = 0; j < n; ++j) {
    const double z = (j + 0.5) * h - H / 2;
    const double w = -d3[ic + grid.nx * j];                            // opening = -D3 (7.1)
    const double W = (1 - nu) / G * std::sqrt(H * H - 4 * z * z) * p;  // (7.8)
    sq += std::pow((w - W) / wmax, 2);
  }
  const double zc = h / 2;
  const double wc = -d3[ic + grid.nx * (n / 2)];
  return {wc / ((1 - nu) / G * std::sqrt(H * H - 4 * zc * zc) * p) - 1, std::sqrt(sq / n)};
}
}  // namespace

TEST_CASE("Sneddon-Elliot: the constant-pressure fracture width converges to (7.8) at first order",
          "[ddm][verification][sneddon]") {
  // Reference: Sneddon & Elliot (1946), eq. (7.8). Constant elements over-predict the width
  // near the centre by ~0.5/n (n elements in height); L/H = 10 adds a small finite-length
  // deficit (a few 0.1 %), so the order is measured from the errors themselves.
  const SneddonRun r10 = sneddon(10), r20 = sneddon(20), r40 = sneddon(40);
  WARN("Sneddon centre error n=10,20,40: " << r10.centre_error << ", " << r20.centre_error << ", "
                                           << r40.centre_error);
  WARN("Sneddon section RMS error / W_max n=10,20,40: " << r10.section_error << ", " << r20.section_error
                                                        << ", " << r40.section_error);
  CHECK(r10.centre_error > 0);
  CHECK(r10.centre_error < 0.6 / 10);
  CHECK(r20.centre_error < 0.6 / 20);
  CHECK(r40.centre_error < 0.6 / 40);
  const double order_centre = std::log2(r20.centre_error / r40.centre_error);
  const double order_section = std::log2(r20.section_error / r40.section_error);
  CHECK(order_centre > 0.8);
  CHECK(order_centre < 1.5);
  CHECK(order_section > 0.8);
  CHECK(order_section < 1.5);
  CHECK(r40.section_error < r20.section_error);
  CHECK(r20.section_error < r10.section_error);
}

TEST_CASE("Penny-shaped crack: the opening follows 8(1-nu^2)p sqrt(a^2-r^2)/(pi E) and the volume converges",
          "[ddm][verification][penny]") {
  // Reference: Sneddon (1946): w(r) = 8 (1-nu^2) p sqrt(a^2 - r^2) / (pi E),
  // V = 16 (1-nu^2) p a^3 / (3 E). Square grid over [-a, a]^2, element active if its centre
  // is inside the circle (staircase boundary: O(h) area and volume errors).
  const ElasticMedium rock(1.06e10, 0.25);
  const double E = rock.youngs_modulus(), nu = 0.25, p = 1e6, R = 10;
  const double V_exact = 16 * (1 - nu * nu) * p * R * R * R / (3 * E);
  std::vector<double> verr, werr;
  for (int n : {16, 32, 64}) {
    const double h = 2 * R / n;
    const CoplanarGrid g{n, n, h / 2, h / 2, Vec3(-R, -R, 0)};
    const CoplanarOperator op(g, rock);
    std::vector<char> active(static_cast<std::size_t>(g.size()));
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i) active[static_cast<std::size_t>(i + n * j)] = g.centre(i, j).norm() < R;
    const CoplanarOpeningSystem sys{&op, active};
    VecX rhs(g.size());
    for (Index k = 0; k < rhs.size(); ++k) rhs[k] = active[static_cast<std::size_t>(k)] ? -p : 0.0;
    VecX d3;
    REQUIRE(
        gmres(sys, rhs, d3, GmresParams{1e-11, 100, 5000}, JacobiPreconditioner(sys.diagonal())).converged);
    double V = 0;
    for (Index k = 0; k < rhs.size(); ++k)
      if (active[static_cast<std::size_t>(k)]) V += -d3[k] * h * h;
    const double rc = g.centre(n / 2, n / 2).norm();
    const double w_exact = 8 * (1 - nu * nu) * p * std::sqrt(R * R - rc * rc) / (pi * E);
    verr.push_back(V / V_exact - 1);
    werr.push_back(-d3[n / 2 + n * (n / 2)] / w_exact - 1);
  }
  WARN("penny volume error n=16,32,64: " << verr[0] << ", " << verr[1] << ", " << verr[2]);
  WARN("penny centre-width error n=16,32,64: " << werr[0] << ", " << werr[1] << ", " << werr[2]);
  CHECK(std::abs(verr[2]) < 0.03);
  CHECK(std::abs(werr[2]) < 0.01);
  const double order = std::log2(verr[1] / verr[2]);
  CHECK(order > 0.8);
  CHECK(order < 1.6);
  CHECK(std::abs(verr[1]) < std::abs(verr[0]));
}

namespace {
NaturalFractureCrossing::Params coarse_case() {
  NaturalFractureCrossing::Params p;  // base case of section 7.3.1, 6 elements in height
  p.element_size = p.hydraulic_height / 6;
  return p;
}
VecX solve_dense(const MatX& A, const VecX& b) {
  VecX x;
  DenseLuSolver{}.solve(A, b, std::vector<char>(static_cast<std::size_t>(A.rows()), 1), x);
  return x;
}
}  // namespace

TEST_CASE("The Figure 7.3 builder meshes the base case with an element edge on the intersection",
          "[ddm][network]") {
  NaturalFractureCrossing::Params p;  // 20 elements in height (h = 3.048 m)
  const FractureNetwork net = NaturalFractureCrossing::build(p);
  // HF: 152.4 / 3.048 = 50 columns x 20 rows; NF: 2 columns (one per side) x 20 rows.
  CHECK(net.size() == 50 * 20 + 2 * 20);
  REQUIRE(net.hydraulic_column.size() == 20);
  REQUIRE(net.natural_column_plus.size() == 20);
  const auto& hf = net.elements[static_cast<std::size_t>(net.hydraulic_column[0])];
  CHECK_THAT(hf.centre().x(), WithinAbs(76.2 - 1.524, 1e-12));  // X = L1 - a
  const auto& nf = net.elements[static_cast<std::size_t>(net.natural_column_plus[0])];
  CHECK_THAT((nf.centre() - Vec3(76.2, 0, nf.centre().z())).norm(), WithinAbs(1.524, 1e-12));
  CHECK_THAT(std::acos(nf.frame().col(0).x()) * 180 / pi, WithinAbs(60.0, 1e-10));
  // Bad geometry is rejected at the call boundary.
  auto bad = p;
  bad.angle_deg = 180;
  CHECK_THROWS_WITH(NaturalFractureCrossing::build(bad),
                    "NaturalFractureCrossing: angle_deg = 180 is outside (0, 180)");
  bad = p;
  bad.natural_length = 0;
  CHECK_THROWS_WITH(NaturalFractureCrossing::build(bad),
                    "NaturalFractureCrossing: natural_length = 0 is outside (0, inf)");
  bad = p;
  bad.natural_height = 30.48;
  bad.natural_offset = 40.0;
  CHECK_THROWS_WITH(NaturalFractureCrossing::build(bad),
                    "NaturalFractureCrossing: natural_offset = 40 is outside [0, 30.48]");
  CHECK_THROWS_WITH(NaturalFractureCrossing::with_location(p, 152.4, 1.0),
                    "NaturalFractureCrossing: location = 1 is outside (0, 1)");
}

TEST_CASE("Dense LU and GMRES solve the network system to the same displacement discontinuities",
          "[ddm][network][solvers]") {
  const ElasticMedium rock(1.06e10, 0.25);
  const FractureNetwork net = NaturalFractureCrossing::build(coarse_case());
  const MatX A = assemble_influence_matrix(net.elements, rock);
  const RemoteStress remote{1.379e7, 1.40e7, 2.0e7};
  const VecX b =
      traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.413e7), remote);
  const VecX x_lu = solve_dense(A, b);
  VecX x_gm;
  GmresSolver gm;
  gm.solve(A, b, std::vector<char>(static_cast<std::size_t>(A.rows()), 1), x_gm);
  CHECK(gm.last.converged);
  CHECK((x_lu - x_gm).norm() <= 1e-9 * x_lu.norm());
  CHECK((A * x_lu - b).norm() <= 1e-10 * b.norm());
}

TEST_CASE("Width scales exactly with 1/G and, for a planar fracture, with (1 - nu)/G (7.3.6)",
          "[ddm][network]") {
  // A ~ G exactly, so D ~ 1/G at fixed nu for any geometry.
  const FractureNetwork net = NaturalFractureCrossing::build(coarse_case());
  const RemoteStress remote{1.379e7, 1.379e7, 2.0e7};
  const VecX b =
      traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.413e7), remote);
  const auto w1 =
      network_widths(net, solve_dense(assemble_influence_matrix(net.elements, {1.06e10, 0.25}), b));
  const auto w2 =
      network_widths(net, solve_dense(assemble_influence_matrix(net.elements, {2.12e10, 0.25}), b));
  CHECK_THAT(w1.hydraulic / w2.hydraulic, WithinRel(2.0, 1e-10));
  CHECK_THAT(w1.natural / w2.natural, WithinRel(2.0, 1e-10));
  // Planar fracture (opening mode only): sigma_33 = G / (4 pi (1 - nu)) I_33 D3, exact.
  const CoplanarGrid g{12, 5, 1.0, 1.0};
  auto planar_width = [&](double G, double nu) {
    const CoplanarOperator op(g, {G, nu});
    const CoplanarOpeningSystem sys{&op, std::vector<char>(static_cast<std::size_t>(g.size()), 1)};
    VecX d3;
    gmres(sys, VecX::Constant(g.size(), -1e6), d3, GmresParams{1e-13, 100, 2000},
          JacobiPreconditioner(sys.diagonal()));
    return -d3[6 + 12 * 2];
  };
  CHECK_THAT(planar_width(1e10, 0.2) / planar_width(1e10 * 0.6 / 0.8, 0.4), WithinRel(1.0, 1e-10));
  // The network couples shear and opening through nu-dependent terms of (7.2): there W_nat is
  // not a function of (1 - nu)/G alone (recorded as a discrepancy with 7.3.6).
  const auto w3 = network_widths(
      net, solve_dense(assemble_influence_matrix(net.elements, {1.06e10 * 0.6 / 0.75, 0.4}), b));
  WARN("network at equal (1-nu)/G, nu 0.25 -> 0.4: W_hyd ratio "
       << w3.hydraulic / w1.hydraulic << ", W_nat ratio " << w3.natural / w1.natural);
  CHECK(std::abs(w3.hydraulic / w1.hydraulic - 1) < 0.05);
}

TEST_CASE("A parallel natural fracture far away does not change the hydraulic-fracture width",
          "[ddm][network]") {
  const ElasticMedium rock(1.06e10, 0.25);
  auto p = coarse_case();
  p.include_natural = false;
  const FractureNetwork hf = NaturalFractureCrossing::build(p);
  std::vector<RectangularElement> both = hf.elements;
  for (const auto& e : hf.elements) {  // a copy 100 H1 away, parallel (stress decays ~ r^-3)
    both.push_back(e.translated(Vec3(0, 100 * p.hydraulic_height, 0)));
  }
  const RemoteStress remote{1.379e7, 1.40e7, 2.0e7};
  auto bc = [&](const std::vector<RectangularElement>& els) {
    return traction_boundary_condition(els, std::vector<double>(els.size(), 1.413e7), remote);
  };
  const VecX d1 = solve_dense(assemble_influence_matrix(hf.elements, rock), bc(hf.elements));
  const VecX d2 = solve_dense(assemble_influence_matrix(both, rock), bc(both));
  // Interaction ~ (size / distance)^3 ~ (2.5 / 100)^3... well below 1e-4 of the width.
  CHECK_THAT(mid_height_opening(hf.hydraulic_column, d2),
             WithinRel(mid_height_opening(hf.hydraulic_column, d1), 1e-4));
}

TEST_CASE(
    "Without stress anisotropy both shear conditions agree, with it only the total-shear-free one cancels "
    "the remote shear",
    "[ddm][network][bc]") {
  const FractureNetwork net = NaturalFractureCrossing::build(coarse_case());
  const std::vector<double> pr(net.elements.size(), 1.413e7);
  const RemoteStress iso{1.379e7, 1.379e7, 2.0e7}, aniso{1.379e7, 1.42e7, 2.0e7};
  CHECK((traction_boundary_condition(net.elements, pr, iso, TotalShearTractionFree{}) -
         traction_boundary_condition(net.elements, pr, iso, InducedShearZero{}))
            .norm() <= 1e-6);
  const VecX b = traction_boundary_condition(net.elements, pr, aniso, TotalShearTractionFree{});
  // On the NF (theta = 60 deg) the remote shear traction is (sigma_Hmax - sigma_hmin) sin cos.
  const Index i = net.natural_column_plus[0];
  CHECK_THAT(std::abs(b[3 * i]), WithinRel((1.42e7 - 1.379e7) * std::sin(pi / 3) * std::cos(pi / 3), 1e-12));
  // Normal: p - sigma_n with sigma_n = sigma_Hmax sin^2 + sigma_hmin cos^2.
  const double sn = 1.42e7 * 0.75 + 1.379e7 * 0.25;
  CHECK_THAT(b[3 * i + 2], WithinRel(-(1.413e7 - sn), 1e-9));
}

TEST_CASE("Non-penetration closes a squeezed natural fracture and restores the hydraulic-fracture width",
          "[ddm][network][contact]") {
  // Section 7.3.2: for large sigma_Hmax the unconstrained W_nat < 0 (unphysical). The
  // constrained solve keeps w >= 0 with compressive contact pressure on closed elements.
  const ElasticMedium rock(1.06e10, 0.25);
  const FractureNetwork net = NaturalFractureCrossing::build(coarse_case());
  const MatX A = assemble_influence_matrix(net.elements, rock);
  const RemoteStress remote{1.379e7, 1.431e7, 2.0e7};
  const VecX b =
      traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.413e7), remote);
  const VecX free_sol = solve_dense(A, b);
  REQUIRE(network_widths(net, free_sol).natural < 0);

  const auto sol = solve_with_non_penetration(A, b, net.natural_mask(), DenseLuSolver{}, BondedContact{});
  const double wscale = network_widths(net, sol.displacement_discontinuity).hydraulic;
  const VecX t = A * sol.displacement_discontinuity;
  for (Index i = 0; i < net.size(); ++i) {
    INFO("element " << i);
    CHECK(sol.opening(i) >= -1e-12 * wscale);
    if (sol.closed[static_cast<std::size_t>(i)]) {
      CHECK(sol.contact_pressure[i] >= 0);
      CHECK(std::abs(sol.opening(i)) <= 1e-12 * wscale);
    } else {
      CHECK_THAT(t[3 * i + 2], WithinAbs(b[3 * i + 2], 1e-6 * b.cwiseAbs().maxCoeff()));
    }
  }
  // Here every NF element closes: bonded contact makes it intact rock, so W_hyd equals the
  // width of the hydraulic fracture alone.
  auto p = coarse_case();
  p.include_natural = false;
  const FractureNetwork hf = NaturalFractureCrossing::build(p);
  const VecX d_alone = solve_dense(
      assemble_influence_matrix(hf.elements, rock),
      traction_boundary_condition(hf.elements, std::vector<double>(hf.elements.size(), 1.413e7), remote));
  CHECK_THAT(network_widths(net, sol.displacement_discontinuity).hydraulic,
             WithinRel(mid_height_opening(hf.hydraulic_column, d_alone), 1e-10));

  // Frictionless contact: closed elements slide with zero shear traction.
  const auto slip =
      solve_with_non_penetration(A, b, net.natural_mask(), GmresSolver{}, FrictionlessContact{});
  const VecX ts = A * slip.displacement_discontinuity;
  for (Index i = 0; i < net.size(); ++i) {
    CHECK(slip.opening(i) >= -1e-10 * wscale);
    CHECK_THAT(ts[3 * i], WithinAbs(b[3 * i], 1e-6 * b.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("GMRES solves a non-symmetric system and reports when it runs out of iterations",
          "[ddm][solvers]") {
  Rng rng(3);
  const Index n = 60;
  MatX A(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i)
      A(i, j) = rng.uniform(-0.2, 0.2) + (i == j ? 4.0 : 0.0) + (i == j + 1 ? 1.0 : 0.0);
  VecX b(n);
  for (Index i = 0; i < n; ++i) b[i] = rng.uniform(-1.0, 1.0);
  VecX x;
  const GmresResult r = gmres(DenseOperator{&A}, b, x, GmresParams{1e-12, 15, 1000});
  CHECK(r.converged);
  CHECK((A * x - b).norm() <= 1e-11 * b.norm());
  VecX y;
  const GmresResult r2 = gmres(DenseOperator{&A}, b, y, GmresParams{1e-12, 5, 3});
  CHECK_FALSE(r2.converged);
  CHECK(r2.iterations == 3);
  CHECK_THROWS_WITH(gmres(DenseOperator{&A}, b, y, GmresParams{0.0, 5, 3}),
                    "gmres: relative_tolerance = 0 is outside (0, inf)");
}

TEST_CASE("The network operator (FFT hydraulic fracture + dense couplings) equals the dense influence matrix",
          "[ddm][network][fft]") {
  const ElasticMedium rock(1.06e10, 0.25);
  const FractureNetwork net = NaturalFractureCrossing::build(coarse_case());
  REQUIRE(net.hydraulic_grid_is_uniform);
  const NetworkOperator op(net.elements, net.grid_nx, net.grid_ny, rock);
  const MatX A = assemble_influence_matrix(net.elements, rock);
  Rng rng(5);
  VecX x(A.cols());
  for (Index k = 0; k < x.size(); ++k) x[k] = rng.uniform(-1.0, 1.0);
  VecX y;
  op.apply(x, y);
  CHECK((y - A * x).norm() <= 1e-13 * (A * x).norm());
  CHECK((op.diagonal() - A.diagonal()).norm() <= 1e-14 * A.diagonal().norm());
  // The constrained solve through the operator (GMRES) matches the dense LU one.
  const VecX b = traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.413e7),
                                             RemoteStress{1.379e7, 1.431e7, 2.0e7});
  const std::vector<char> all(net.elements.size(), 1);
  const auto s_op = solve_with_non_penetration(op, b, all, GmresParams{1e-12, 100, 20000});
  const auto s_lu = solve_with_non_penetration(A, b, all, DenseLuSolver{});
  CHECK(s_op.closed == s_lu.closed);
  CHECK((s_op.displacement_discontinuity - s_lu.displacement_discontinuity).norm() <=
        1e-9 * s_lu.displacement_discontinuity.norm());
  // A mesh whose leading elements are not a uniform grid is rejected.
  auto p = coarse_case();
  p = NaturalFractureCrossing::with_location(p, 152.4, 0.3);  // L1 / n1 != L2 / n2
  const FractureNetwork skew = NaturalFractureCrossing::build(p);
  CHECK_FALSE(skew.hydraulic_grid_is_uniform);
  CHECK_THROWS_WITH(NetworkOperator(skew.elements, skew.grid_nx, skew.grid_ny, rock),
                    Catch::Contains("does not continue the uniform coplanar grid"));
}
