// Benchmark of the fracture-scale proppant transport step (fracture/proppant/transport.hpp): a
// slot of nx x nz cells (2 m x 1 m each, 5 mm wide) with a divergence-free circulation (stream
// function psi0 sin(pi x/L) sin(pi z/H)), a 0.2 suspension in its left half settling by Liu's
// law (5.1) with the slip h(c, d/W) (5.2). One hydraulic step of 20 s per iteration, state reset
// each time. Items are cell sub-steps (cells x sub-steps taken).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "proppant/fracture/proppant/transport_models.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {

struct Slot {
  TransportGrid grid;
  std::vector<double> w, qx, qz;
  VecX m0;
};

Slot make_slot(Index nx, Index nz) {
  Slot s{{nx, nz, 2.0, 1.0}, {}, {}, {}, {}};
  const auto& g = s.grid;
  const double lx = g.hx * static_cast<double>(nx), lz = g.hz * static_cast<double>(nz),
               psi0 = 0.05;                 // m^3/s
  const auto psi = [&](Index i, Index j) {  // at vertex (i, j) = (i hx, j hz)
    return psi0 * std::sin(pi * static_cast<double>(i) * g.hx / lx) *
           std::sin(pi * static_cast<double>(j) * g.hz / lz);
  };
  s.w.assign(static_cast<std::size_t>(g.cells()), 5e-3);
  s.qx.resize(static_cast<std::size_t>(g.x_edges()));
  s.qz.resize(static_cast<std::size_t>(g.z_edges()));
  for (Index j = 0; j < nz; ++j)
    for (Index i = 0; i + 1 < nx; ++i)
      s.qx[static_cast<std::size_t>(g.x_edge(i, j))] = (psi(i + 1, j + 1) - psi(i + 1, j)) / g.hz;
  for (Index j = 0; j + 1 < nz; ++j)
    for (Index i = 0; i < nx; ++i)
      s.qz[static_cast<std::size_t>(g.z_edge(i, j))] = -(psi(i + 1, j + 1) - psi(i, j + 1)) / g.hx;
  s.m0 = VecX::Zero(g.cells());
  for (Index j = 0; j < nz; ++j)
    for (Index i = 0; i < nx / 2; ++i) s.m0[g.cell(i, j)] = 0.2 * 5e-3;
  return s;
}

template <class Transport>
void BM_TransportStep(benchmark::State& state) {
  const Slot s = make_slot(state.range(0), state.range(1));
  Transport tr(s.grid);
  const TransportStep in{20.0, as_span(s.w), as_span(s.w), as_span(s.qx), as_span(s.qz), {}};
  std::int64_t cell_substeps = 0;
  for (auto _ : state) {
    tr.set_proppant_width(s.m0);
    cell_substeps += tr.step(in).substeps * s.grid.cells();
    benchmark::DoNotOptimize(tr.proppant_width().data());
  }
  state.SetItemsProcessed(cell_substeps);
  state.counters["substeps"] =
      benchmark::Counter(static_cast<double>(cell_substeps) / static_cast<double>(s.grid.cells()),
                         benchmark::Counter::kAvgIterations);
}
BENCHMARK_TEMPLATE(BM_TransportStep, LiuSlipTransport<DonorCell>)->Args({128, 32})->Args({256, 64});
BENCHMARK_TEMPLATE(BM_TransportStep, LiuSlipTransport<Muscl<VanLeer>>)->Args({128, 32})->Args({256, 64});

}  // namespace
