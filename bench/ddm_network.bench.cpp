// Base case of Figure 7.4 (20 elements in height, 1040 elements, 3120 unknowns): assembly and
// solve, unconstrained and with non-penetration. Items = elements.
#include <benchmark/benchmark.h>

#include "proppant/ddm.hpp"

using namespace proppant;
using namespace proppant::ddm;

namespace {
const ElasticMedium rock(1.06e10, 0.25);

struct BaseCase {
  FractureNetwork net = NaturalFractureCrossing::build({});
  VecX rhs(double sigma_Hmax) const {
    return traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.413e7),
                                       RemoteStress{1.379e7, sigma_Hmax, 2.0e7});
  }
};

template <class Solver>
void BM_BaseCaseAssembleAndSolve(benchmark::State& state) {
  const BaseCase bc;
  const VecX b = bc.rhs(1.379e7);
  MatX A;
  assemble_influence_matrix(bc.net.elements, rock, A);  // storage allocated once, outside the loop
  const std::vector<char> all(3 * bc.net.elements.size(), 1);
  for (auto _ : state) {
    assemble_influence_matrix(bc.net.elements, rock, A);
    VecX x;
    Solver{}.solve(A, b, all, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * bc.net.size());
}
BENCHMARK_TEMPLATE(BM_BaseCaseAssembleAndSolve, GmresSolver)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The GMRES solve alone (A assembled once).
void BM_BaseCaseGmresOnly(benchmark::State& state) {
  const BaseCase bc;
  const VecX b = bc.rhs(1.379e7);
  const MatX A = assemble_influence_matrix(bc.net.elements, rock);
  const std::vector<char> all(3 * bc.net.elements.size(), 1);
  int iters = 0;
  for (auto _ : state) {
    VecX x;
    GmresSolver gm;
    gm.solve(A, b, all, x);
    iters = gm.last.iterations;
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["gmres_iterations"] = iters;
  state.SetItemsProcessed(state.iterations() * bc.net.size());
}
BENCHMARK(BM_BaseCaseGmresOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_TEMPLATE(BM_BaseCaseAssembleAndSolve, DenseLuSolver)->Unit(benchmark::kMillisecond)->Iterations(3);

// Fresh allocation each time (includes the page faults of a 78 MB matrix).
void BM_BaseCaseFreshAssembleAndGmres(benchmark::State& state) {
  const BaseCase bc;
  const VecX b = bc.rhs(1.379e7);
  const std::vector<char> all(3 * bc.net.elements.size(), 1);
  for (auto _ : state) {
    const MatX A = assemble_influence_matrix(bc.net.elements, rock);
    VecX x;
    GmresSolver{}.solve(A, b, all, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * bc.net.size());
}
BENCHMARK(BM_BaseCaseFreshAssembleAndGmres)->Unit(benchmark::kMillisecond);

// Non-penetration (sigma_Hmax = 1.42e7 Pa closes the NF): active set with warm-started GMRES.
void BM_BaseCaseNonPenetration(benchmark::State& state) {
  const BaseCase bc;
  const VecX b = bc.rhs(1.42e7);
  const MatX A = assemble_influence_matrix(bc.net.elements, rock);
  int iters = 0;
  for (auto _ : state) {
    const auto sol =
        solve_with_non_penetration(A, b, bc.net.natural_mask(), GmresSolver{}, FrictionlessContact{});
    iters = sol.active_set_iterations;
    benchmark::DoNotOptimize(sol.displacement_discontinuity.data());
  }
  state.counters["active_set_iterations"] = iters;
  state.SetItemsProcessed(state.iterations() * bc.net.size());
}
BENCHMARK(BM_BaseCaseNonPenetration)->Unit(benchmark::kMillisecond);
// NetworkOperator: FFT for the HF-HF block + dense HF<->NF couplings (set-up + GMRES).
void BM_BaseCaseNetworkOperator(benchmark::State& state) {
  const BaseCase bc;
  const VecX b = bc.rhs(1.379e7);
  int iters = 0;
  for (auto _ : state) {
    const NetworkOperator op(bc.net.elements, bc.net.grid_nx, bc.net.grid_ny, rock);
    VecX x;
    const auto r = gmres(op, b, x, GmresParams{1e-12, 100, 20000}, JacobiPreconditioner(op.diagonal()));
    iters = r.iterations;
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["gmres_iterations"] = iters;
  state.SetItemsProcessed(state.iterations() * bc.net.size());
}
BENCHMARK(BM_BaseCaseNetworkOperator)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Non-penetration through the NetworkOperator (sigma_Hmax = 1.42e7 Pa), set-up included.
void BM_BaseCaseNetworkOperatorNonPenetration(benchmark::State& state) {
  const BaseCase bc;
  const VecX b = bc.rhs(1.42e7);
  for (auto _ : state) {
    const NetworkOperator op(bc.net.elements, bc.net.grid_nx, bc.net.grid_ny, rock);
    const auto sol = solve_with_non_penetration(op, b, std::vector<char>(bc.net.elements.size(), 1),
                                                GmresParams{1e-12, 100, 20000});
    benchmark::DoNotOptimize(sol.displacement_discontinuity.data());
  }
  state.SetItemsProcessed(state.iterations() * bc.net.size());
}
BENCHMARK(BM_BaseCaseNetworkOperatorNonPenetration)->Unit(benchmark::kMillisecond)->MinTime(2.0);
// Contact solve, old vs new, on the same dense matrix: the primal-dual active set on the full
// system (the method before issue 10; dense LU per step) against the LCP solve (one LU of the
// free block, active set / Lemke on the Schur complement, one polishing LU). Issue-10 probe mesh
// (H1/12, L3 = 24.384 m, p = 1.413e7 Pa), at angles and loads where both converge.
struct Probe {
  FractureNetwork net;
  MatX A;
  VecX b;
  Probe(double angle, double sigma_Hmax) {
    NaturalFractureCrossing::Params p;
    p.element_size = p.hydraulic_height / 12;
    p.natural_length = 24.384;
    p.angle_deg = angle;
    net = NaturalFractureCrossing::build(p);
    A = assemble_influence_matrix(net.elements, rock);
    b = traction_boundary_condition(net.elements, std::vector<double>(net.elements.size(), 1.413e7),
                                    RemoteStress{1.379e7, sigma_Hmax, 2.0e7});
  }
};
void BM_ContactOldActiveSet(benchmark::State& state) {
  const Probe pr(static_cast<double>(state.range(0)), 1.413e7);
  int iters = 0;
  for (auto _ : state) {
    const auto sol = ddm::detail::active_set_contact<FrictionlessContact>(
        pr.net.size(), pr.b, pr.net.natural_mask(),
        [&](const std::vector<char>& free, VecX& D) { DenseLuSolver{}.solve(pr.A, pr.b, free, D); },
        [&](const VecX& D, VecX& AD) { AD.noalias() = pr.A * D; }, 100);
    iters = sol.active_set_iterations;
    benchmark::DoNotOptimize(sol.displacement_discontinuity.data());
  }
  state.counters["linear_solves"] = iters;
}
void BM_ContactLcp(benchmark::State& state) {
  const Probe pr(static_cast<double>(state.range(0)), 1.413e7);
  int iters = 0, pivots = 0;
  for (auto _ : state) {
    const auto sol = solve_with_non_penetration(pr.A, pr.b, pr.net.natural_mask());
    iters = sol.active_set_iterations;
    pivots = sol.lemke_pivots;
    benchmark::DoNotOptimize(sol.displacement_discontinuity.data());
  }
  state.counters["lcp_active_set_plus_polish"] = iters;
  state.counters["lemke_pivots"] = pivots;
}
BENCHMARK(BM_ContactOldActiveSet)->Arg(30)->Arg(60)->Arg(90)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactLcp)->Arg(30)->Arg(60)->Arg(90)->Unit(benchmark::kMillisecond);
}  // namespace
