// The fracture layer's elasticity (fracture::Elasticity: the coplanar DD opening block applied by
// FFT on the zero-filled mesh) on n x n meshes, n = 64 ... 512: one product C w per iteration.
// Items = elements, so items/s staying nearly flat means N log N; docs/performance.md reports the
// exponent b of a least-squares fit t = a N^b over the five sizes (N log N from 64^2 to 512^2
// gives b = 1.08-1.10 by itself).
#include <benchmark/benchmark.h>

#include "proppant/fracture/elasticity.hpp"

using namespace proppant;
using namespace proppant::fracture;

namespace {

void BM_FractureElasticityApply(benchmark::State& state) {
  const Index n = state.range(0);
  const Mesh mesh = Mesh::centred(n, n, 0.5 * n, 0.5 * n);
  const Elasticity el(mesh, 3.3e10, 0.4);
  VecX w = VecX::Zero(mesh.size()), p;
  for (Index c = 0; c < mesh.size(); ++c) {
    const double r = std::hypot(mesh.x(c), mesh.z(c));
    if (r < 0.4 * n) w[c] = 1e-3 * std::sqrt(1.0 - r * r / (0.16 * n * n));
  }
  ddm::CoplanarOperator::Workspace ws = el.coplanar_operator().workspace();
  el.apply(w, p, ws);  // plans and buffers
  for (auto _ : state) {
    el.apply(w, p, ws);
    benchmark::DoNotOptimize(p.data());
  }
  state.SetItemsProcessed(state.iterations() * mesh.size());
}
BENCHMARK(BM_FractureElasticityApply)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->Arg(384)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond);

}  // namespace
