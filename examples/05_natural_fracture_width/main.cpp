// Example 05: width of a dilated natural fracture (chapter 7 of the dissertation).
//
// A vertical hydraulic fracture (HF) is crossed by a natural fracture (NF), Figure 7.3; both
// are filled with fluid at one pressure p and the 3D displacement discontinuity method gives
// their widths. The program reproduces Figure 7.2 (Sneddon-Elliot verification) and the
// studies of Figures 7.4-7.11, each solved twice: unconstrained (as in the dissertation, where
// W_nat may come out negative) and with the non-penetration constraint (a closed NF carries
// contact pressure and slides without friction). Section 7.4: d / W_nat for 0.25 mm and 0.4 mm proppant.
//
//   example_05_natural_fracture_width [--case all|sneddon|base|pressure|height|partial|length|
//                                      natural-length|location|orientation]
//                                     [--elements-in-height N] --out DIR
//
// Writes one CSV per figure into DIR and draws PNGs with plot.py.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "proppant/core/units.hpp"
#include "proppant/ddm.hpp"
#include "proppant/io/csv.hpp"
#include "proppant/io/plot.hpp"
#include "run_guarded.hpp"

using namespace proppant;
using namespace proppant::ddm;
namespace fs = std::filesystem;

namespace {

// Base case of section 7.3.1.
const ElasticMedium rock(1.06e10, 0.25);
constexpr double sigma_hmin = 1.379e7;  // [Pa] (2000 psi)
constexpr double sigma_v = 2.0e7;       // [Pa] not given in the text; it does not enter (vertical fractures)
constexpr double base_pressure = 1.448e7;  // [Pa] (2100 psi) our choice for Fig. 7.4 and the sweeps
// Several sigma_Hmax (the figures' values are not in the text): 2000, 2025, 2050, 2075 psi.
const std::vector<double> sigma_Hmax_values{1.379e7, 1.396e7, 1.413e7, 1.431e7};

struct Widths {
  NetworkWidths unconstrained, constrained;
  NetworkWidths literal_76;  // unconstrained with the induced shear set to zero (7.6 as printed)
  VecX d_free, d_contact;
};

// One geometry: set up once, solved for many loads. A uniform HF grid uses NetworkOperator
// (FFT for the HF-HF block, dense couplings to the NF); otherwise the dense A of (7.7).
class Study {
 public:
  explicit Study(const NaturalFractureCrossing::Params& p) : net_(NaturalFractureCrossing::build(p)) {
    if (net_.hydraulic_grid_is_uniform) {
      op_.emplace(net_.elements, net_.grid_nx, net_.grid_ny, rock);
    } else {
      assemble_influence_matrix(net_.elements, rock, A_);
    }
    all_elements_.assign(net_.elements.size(), 1);
  }
  const FractureNetwork& network() const { return net_; }

  Widths solve(double pressure, double sigma_Hmax, bool with_literal_7_6 = false) const {
    const RemoteStress remote{sigma_hmin, sigma_Hmax, sigma_v};
    const std::vector<double> pr(net_.elements.size(), pressure);
    const VecX b = traction_boundary_condition(net_.elements, pr, remote, TotalShearTractionFree{});
    const VecX b76 = traction_boundary_condition(net_.elements, pr, remote, InducedShearZero{});
    const std::vector<char> none(net_.elements.size(), 0);
    Widths w;
    // An empty may_close set is the unconstrained solve (one linear solve).
    w.d_free = solve_contact(b, none).displacement_discontinuity;
    VecX d76 = w.d_free;
    if (with_literal_7_6) d76 = solve_contact(b76, none).displacement_discontinuity;
    // Every element may close (the HF too, when p <= sigma_hmin as in section 7.3.3's 1.379e7 Pa).
    w.d_contact = solve_contact(b, all_elements_).displacement_discontinuity;
    w.unconstrained = network_widths(net_, w.d_free);
    w.constrained = network_widths(net_, w.d_contact);
    w.literal_76 = network_widths(net_, d76);
    return w;
  }

 private:
  NonPenetrationSolution solve_contact(const VecX& b, const std::vector<char>& may_close) const {
    if (op_)
      return solve_with_non_penetration(*op_, b, may_close, GmresParams{1e-12, 100, 20000},
                                        FrictionlessContact{});
    return solve_with_non_penetration(A_, b, may_close, GmresSolver{}, FrictionlessContact{});
  }
  FractureNetwork net_;
  std::optional<NetworkOperator> op_;
  MatX A_;
  std::vector<char> all_elements_;
};

NaturalFractureCrossing::Params base_params(int elements_in_height) {
  NaturalFractureCrossing::Params p;
  p.element_size = p.hydraulic_height / elements_in_height;
  return p;
}

const std::vector<std::string> sweep_columns{"x",
                                             "sigma_Hmax",
                                             "W_nat_unconstrained",
                                             "W_hyd_unconstrained",
                                             "W_nat_constrained",
                                             "W_hyd_constrained",
                                             "unconstrained_W_nat_negative"};

void sneddon(int n, const fs::path& file) {
  // Section 7.2.2: H = 10 m, L = 100 m, G = 1.06e10 Pa, nu = 0.3, p_net = 3.447e6 Pa.
  const double H = 10, L = 100, G = 1.06e10, nu = 0.3, p = 3.447e6, h = H / n;
  const CoplanarGrid grid{static_cast<Index>(std::lround(L / h)), n, h / 2, h / 2};
  const CoplanarOperator op(grid, {G, nu});
  const CoplanarOpeningSystem sys{&op, std::vector<char>(static_cast<std::size_t>(grid.size()), 1)};
  VecX d3;
  const auto res = gmres(sys, VecX::Constant(grid.size(), -p), d3, GmresParams{1e-12, 100, 5000},
                         JacobiPreconditioner(sys.diagonal()));
  if (!res.converged) throw ConvergenceError("sneddon: GMRES did not converge");
  const double wmax = (1 - nu) / G * H * p;  // (7.9)
  io::CsvWriter csv(file, {"z_over_half_height", "width_over_wmax", "analytical_over_wmax"});
  const Index ic = grid.nx / 2;
  for (Index j = 0; j < n; ++j) {
    const double z = (j + 0.5) * h - H / 2;
    csv.row({z / (H / 2), -d3[ic + grid.nx * j] / wmax, std::sqrt(H * H - 4 * z * z) / H});
  }
  const double zc = h / 2;
  std::printf("Sneddon n = %3d: centre width / (7.8) - 1 = %+.4f (%d GMRES iterations)\n", n,
              -d3[ic + grid.nx * (n / 2)] / ((1 - nu) / G * std::sqrt(H * H - 4 * zc * zc) * p) - 1,
              res.iterations);
}

void base_case(int n, const fs::path& out) {
  const Study s(base_params(n));
  const Widths w = s.solve(base_pressure, sigma_hmin);
  const auto& net = s.network();
  io::CsvWriter csv(out / "fig7_4_width_vs_height.csv", {"z", "W_hyd_unconstrained", "W_hyd_constrained",
                                                         "W_nat_unconstrained", "W_nat_constrained"});
  for (std::size_t k = 0; k < net.hydraulic_column.size(); ++k) {
    const Index h = net.hydraulic_column[k];
    const Index nf = k < net.natural_column_plus.size() ? net.natural_column_plus[k] : -1;
    csv.row({net.elements[static_cast<std::size_t>(h)].centre().z(), -w.d_free[3 * h + 2],
             -w.d_contact[3 * h + 2], nf >= 0 ? -w.d_free[3 * nf + 2] : 0.0,
             nf >= 0 ? -w.d_contact[3 * nf + 2] : 0.0});
  }
  std::printf("Fig 7.4 base case (p = %.4g Pa, sigma_Hmax = sigma_hmin): W_hyd = %.4e m, W_nat = %.4e m\n",
              base_pressure, w.unconstrained.hydraulic, w.unconstrained.natural);
}

void pressure_study(int n, const fs::path& out) {
  const Study s(base_params(n));
  auto cols = sweep_columns;
  cols.insert(cols.end(),
              {"W_nat_literal_7_6", "W_hyd_literal_7_6", "d_over_W_nat_0_25mm", "d_over_W_nat_0_4mm"});
  io::CsvWriter csv(out / "fig7_5_width_vs_pressure.csv", cols);
  int negative = 0, total = 0;
  for (double sH : sigma_Hmax_values) {
    for (double psi = 2000; psi <= 2300.5; psi += 25) {  // p = 2000 ... 2300 psi
      const double p = psi * units::pascals_per_psi;
      const Widths w = s.solve(p, sH, true);
      const double wn = w.constrained.natural;
      // Section 7.4: d / W_nat; a closed NF (W_nat = 0) excludes any proppant (ratio inf -> -1).
      const double r25 = wn > 1e-12 ? 0.25e-3 / wn : -1.0, r40 = wn > 1e-12 ? 0.4e-3 / wn : -1.0;
      csv.row({p, sH, w.unconstrained.natural, w.unconstrained.hydraulic, w.constrained.natural,
               w.constrained.hydraulic, w.unconstrained.natural < 0 ? 1.0 : 0.0, w.literal_76.natural,
               w.literal_76.hydraulic, r25, r40});
      negative += w.unconstrained.natural < 0;
      ++total;
    }
  }
  std::printf("Fig 7.5: %d of %d (p, sigma_Hmax) cases give a negative unconstrained W_nat\n", negative,
              total);
}

template <class Modify>
void geometry_sweep(const char* file, const std::vector<double>& xs, int n, const fs::path& out,
                    Modify modify, const std::vector<double>& pressures = {base_pressure}) {
  auto cols = sweep_columns;
  cols.push_back("pressure");
  io::CsvWriter csv(out / file, cols);
  for (double x : xs) {
    auto p = base_params(n);
    modify(p, x);
    const Study s(p);
    for (double pr : pressures) {
      for (double sH : sigma_Hmax_values) {
        const Widths w = s.solve(pr, sH);
        csv.row({x, sH, w.unconstrained.natural, w.unconstrained.hydraulic, w.constrained.natural,
                 w.constrained.hydraulic, w.unconstrained.natural < 0 ? 1.0 : 0.0, pr});
      }
    }
  }
  std::printf("%s: %zu geometries\n", file, xs.size());
}

int run(int argc, char** argv) {
  std::string which = "all";
  int n = 20;
  std::string out_dir = "example_05_output";
  proppant::examples::Args args("example_05_natural_fracture_width",
                                "Figures 7.2, 7.4-7.11: natural- and hydraulic-fracture widths by 3D DDM");
  args.choice("--case", which,
              {"all", "sneddon", "base", "pressure", "height", "partial", "length", "natural-length",
               "location", "orientation"},
              "which figure(s) to compute")
      .integer("--elements-in-height", n, "DD elements over the hydraulic-fracture height", 2, 400)
      .text("--out", out_dir, "output directory");
  args.parse(argc, argv);
  const fs::path out = out_dir;
  fs::create_directories(out);
  const auto t0 = std::chrono::steady_clock::now();
  const bool all = which == "all";
  {
    if (which == "sneddon") sneddon(n, out / "sneddon.csv");
    if (all) {
      // Figure 7.2 at the dissertation's resolutions (or coarser ones for a quick run).
      for (int m : (n >= 20 ? std::vector<int>{10, 20, 40} : std::vector<int>{n, 2 * n}))
        sneddon(m, out / ("fig7_2_sneddon_n" + std::to_string(m) + ".csv"));
      sneddon(n, out / "sneddon.csv");
    }
    if (all || which == "base") base_case(n, out);
    if (all || which == "pressure") pressure_study(n, out);
    if (all || which == "height") {
      // Figure 7.6: H1 = H2, H3 = 0, 20 elements in height (the element size follows H1);
      // p = 1.379e7 and 1.413e7 Pa as printed (1.379e7 = sigma_hmin: zero HF net pressure),
      // plus 1.448e7 Pa.
      geometry_sweep("fig7_6_width_vs_height.csv", {30.48, 45.72, 60.96, 76.2, 91.44}, n, out,
                     [n](auto& p, double H) {
                       p.hydraulic_height = p.natural_height = H;
                       p.element_size = H / n;
                     },
                     {1.379e7, 1.413e7, 1.448e7});
    }
    if (all || which == "partial") {
      // Figure 7.7: full (H2 = 60.96 m) and partial (H2 = 30.48 m, H3 = 15.24 m) NF, vs sigma_Hmax.
      geometry_sweep("fig7_7_full_vs_partial_height.csv", {60.96, 30.48}, n, out, [](auto& p, double H2) {
        p.natural_height = H2;
        p.natural_offset = (p.hydraulic_height - H2) / 2;
      });
    }
    if (all || which == "length") {
      geometry_sweep("fig7_8_width_vs_hf_length.csv", {76.2, 152.4, 304.8}, n, out,
                     [](auto& p, double total) { p.hydraulic_length_1 = p.hydraulic_length_2 = total / 2; });
    }
    if (all || which == "natural-length") {
      geometry_sweep("fig7_9_width_vs_nf_length.csv", {3.048, 6.096, 12.192, 18.288, 24.384}, n, out,
                     [](auto& p, double L3) { p.natural_length = L3; });
    }
    if (all || which == "location") {
      geometry_sweep("fig7_10_width_vs_location.csv", {0.1, 0.2, 0.3, 0.4, 0.5}, n, out,
                     [](auto& p, double loc) { p = NaturalFractureCrossing::with_location(p, 152.4, loc); });
    }
    if (all || which == "orientation") {
      geometry_sweep("fig7_11_width_vs_orientation.csv", {60.0, 75.0, 90.0}, n, out,
                     [](auto& p, double th) { p.angle_deg = th; });
    }
  }
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("done in %.1f s; CSV in %s\n", dt, out.string().c_str());
  io::run_plot_script(fs::path(PROPPANT_EXAMPLE_SOURCE_DIR) / "plot.py", out);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&] { return run(argc, argv); });
}
