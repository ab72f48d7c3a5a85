// Coplanar n x n grids: opening-block products and solves, dense vs FFT. Items = elements.
// The dense opening block at 256^2 elements would take 65536^2 x 8 B = 34 GB: not run.
#include <benchmark/benchmark.h>

#include "proppant/ddm.hpp"

using namespace proppant;
using namespace proppant::ddm;

namespace {
const ElasticMedium rock(1.06e10, 0.25);

CoplanarGrid square(Index n) { return CoplanarGrid{n, n, 0.5, 0.5}; }

MatX dense_opening_block(const CoplanarGrid& g) {
  const auto els = g.elements();
  const Index n = g.size();
  MatX K(n, n);
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) {
      const Vec3 x = els[static_cast<std::size_t>(j)].to_local(els[static_cast<std::size_t>(i)].centre());
      K(i, j) = coplanar_unit_tractions(x[0], x[1], g.half_length, g.half_height, rock).normal_from_opening;
    }
  return K;
}

void BM_CoplanarProductFft(benchmark::State& state) {
  const CoplanarGrid g = square(state.range(0));
  const CoplanarOperator op(g, rock);
  VecX d = VecX::Ones(g.size()), t;
  for (auto _ : state) {
    op.apply_opening(d, t);
    benchmark::DoNotOptimize(t.data());
  }
  state.SetItemsProcessed(state.iterations() * g.size());
}
BENCHMARK(BM_CoplanarProductFft)->Arg(64)->Arg(128)->Arg(256)->Arg(512)->Unit(benchmark::kMillisecond);

void BM_CoplanarProductDense(benchmark::State& state) {
  const CoplanarGrid g = square(state.range(0));
  const MatX K = dense_opening_block(g);
  VecX d = VecX::Ones(g.size()), t;
  for (auto _ : state) {
    t.noalias() = K * d;
    benchmark::DoNotOptimize(t.data());
  }
  state.SetItemsProcessed(state.iterations() * g.size());
}
BENCHMARK(BM_CoplanarProductDense)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

// Uniform pressure on the whole square: operator set-up + GMRES to 1e-10 with the preconditioner
// that make_preconditioner(system) builds (its set-up is timed too).
template <class MakePreconditioner>
void coplanar_solve(benchmark::State& state, MakePreconditioner make_preconditioner) {
  const CoplanarGrid g = square(state.range(0));
  int iters = 0;
  for (auto _ : state) {
    const CoplanarOperator op(g, rock);
    const CoplanarOpeningSystem sys{&op, std::vector<char>(static_cast<std::size_t>(g.size()), 1)};
    VecX d3;
    const auto r = gmres(sys, VecX::Constant(g.size(), -1e6), d3, GmresParams{1e-10, 100, 10000},
                         make_preconditioner(sys));
    iters = r.iterations;
    benchmark::DoNotOptimize(d3.data());
  }
  state.counters["gmres_iterations"] = iters;
  state.SetItemsProcessed(state.iterations() * g.size());
}

// Jacobi-GMRES.
void BM_CoplanarSolveFftGmres(benchmark::State& state) {
  coplanar_solve(state,
                 [](const CoplanarOpeningSystem& sys) { return JacobiPreconditioner(sys.diagonal()); });
}
BENCHMARK(BM_CoplanarSolveFftGmres)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// The same solve preconditioned by tile block Jacobi (exact kernel entries of each tile x tile
// patch, LU-factorised): args = grid side, tile side. Set-up (operator + factorisation) included.
void BM_CoplanarSolveFftGmresTiles(benchmark::State& state) {
  coplanar_solve(state, [&](const CoplanarOpeningSystem& sys) {
    return CoplanarTilePreconditioner(sys, state.range(1));
  });
}
BENCHMARK(BM_CoplanarSolveFftGmresTiles)
    ->Args({64, 8})
    ->Args({128, 8})
    ->Args({256, 8})
    ->Args({64, 16})
    ->Args({128, 16})
    ->Args({256, 16})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// Dense opening block: assembly + LU (O(N^3)); 64^2 = 4096 elements.
void BM_CoplanarSolveDenseLu(benchmark::State& state) {
  const CoplanarGrid g = square(state.range(0));
  for (auto _ : state) {
    const MatX K = dense_opening_block(g);
    const VecX d3 = K.partialPivLu().solve(VecX::Constant(g.size(), -1e6));
    benchmark::DoNotOptimize(d3.data());
  }
  state.SetItemsProcessed(state.iterations() * g.size());
}
BENCHMARK(BM_CoplanarSolveDenseLu)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(1);
}  // namespace
