// The coplanar FFT operator as the fracture simulator uses it: copies per thread, per-thread
// workspaces, real-space kernel entries, and the tile block-Jacobi preconditioner.
#include <catch2/catch.hpp>

#include <thread>
#include <vector>

#include "proppant/core/rng.hpp"
#include "proppant/core/solvers/gmres.hpp"
#include "proppant/ddm/coplanar_operator.hpp"
#include "proppant/ddm/influence_matrix.hpp"

using namespace proppant;
using namespace proppant::ddm;
using Catch::Matchers::WithinRel;

namespace {
const ElasticMedium rock(1.06e10, 0.25);

VecX random_vector(Index n, std::uint64_t seed) {
  Rng rng(seed);
  VecX v(n);
  for (Index k = 0; k < n; ++k) v[k] = rng.uniform(-1.0, 1.0);
  return v;
}
}  // namespace

TEST_CASE("Coplanar operator copies and per-thread workspaces give the serial products bitwise, concurrently",
          "[ddm][coplanar][threads]") {
  const CoplanarGrid g{37, 29, 0.6, 0.4};
  const CoplanarOperator op(g, rock);
  constexpr int threads = 4, rounds = 20;
  std::vector<VecX> inputs, expected(threads);
  for (int t = 0; t < threads; ++t) {
    inputs.push_back(random_vector(g.size(), 100 + static_cast<std::uint64_t>(t)));
    op.apply_opening(inputs.back(), expected[static_cast<std::size_t>(t)]);
  }
  // (a) one copy per thread, (b) one shared operator with one Workspace per thread.
  std::vector<int> mismatches(2 * threads, 0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&, t] {
      const CoplanarOperator mine = op;  // copy: shares the kernels, owns its buffers
      VecX out;
      for (int r = 0; r < rounds; ++r) {
        mine.apply_opening(inputs[static_cast<std::size_t>(t)], out);
        if (out != expected[static_cast<std::size_t>(t)]) ++mismatches[static_cast<std::size_t>(t)];
      }
    });
    pool.emplace_back([&, t] {
      CoplanarOperator::Workspace ws = op.workspace();
      VecX out;
      for (int r = 0; r < rounds; ++r) {
        op.apply_opening(inputs[static_cast<std::size_t>(t)], out, ws);
        if (out != expected[static_cast<std::size_t>(t)]) ++mismatches[static_cast<std::size_t>(threads + t)];
      }
    });
  }
  for (auto& th : pool) th.join();
  for (int m : mismatches) CHECK(m == 0);
  // Copy assignment keeps working after the source is gone.
  CoplanarOperator later(CoplanarGrid{3, 3, 1.0, 1.0}, rock);
  {
    const CoplanarOperator tmp(g, rock);
    later = tmp;
  }
  VecX out;
  later.apply_opening(inputs[0], out);
  CHECK(out == expected[0]);
}

TEST_CASE("Coplanar kernel entries equal the dense influence matrix and rebuild the FFT product",
          "[ddm][coplanar][entries]") {
  const CoplanarGrid g{7, 5, 0.8, 0.5};
  const CoplanarOperator op(g, rock);
  const MatX A = assemble_influence_matrix(g.elements(), rock);  // interleaved (D1, D2, D3)
  MatX K33(g.size(), g.size());
  for (Index r = 0; r < g.size(); ++r) {
    for (Index c = 0; c < g.size(); ++c) {
      const Index dx = r % g.nx - c % g.nx, dy = r / g.nx - c / g.nx;
      const CoplanarKernelEntries e = op.entries(dx, dy);
      const double scale = std::abs(A(3 * r + 2, 3 * r + 2));
      CHECK(std::abs(e.s33_from_d3 - A(3 * r + 2, 3 * c + 2)) <= 1e-13 * scale);
      CHECK(std::abs(e.s13_from_d1 - A(3 * r, 3 * c)) <= 1e-13 * scale);
      CHECK(std::abs(e.s13_from_d2 - A(3 * r, 3 * c + 1)) <= 1e-13 * scale);
      CHECK(std::abs(e.s23_from_d1 - A(3 * r + 1, 3 * c)) <= 1e-13 * scale);
      CHECK(std::abs(e.s23_from_d2 - A(3 * r + 1, 3 * c + 1)) <= 1e-13 * scale);
      CHECK(op.opening_entry(dx, dy) == e.s33_from_d3);
      K33(r, c) = e.s33_from_d3;
    }
  }
  const VecX d = random_vector(g.size(), 3);
  VecX t;
  op.apply_opening(d, t);
  CHECK((t - K33 * d).norm() <= 1e-13 * t.norm());
  CHECK(op.opening_entry(g.nx, 0) == 0.0);  // no such pair in the grid
  CHECK_THAT(op.opening_entry(0, 0), WithinRel(op.self_influence()[2], 1e-15));
}

TEST_CASE("Tile block-Jacobi preconditioning cuts the GMRES iterations of a penny-shaped crack",
          "[ddm][coplanar][preconditioner]") {
  // Uniform pressure on a circular footprint of a 64 x 64 grid: same solution, fewer iterations.
  const Index n = 64;
  const double R = 10, h = 2 * R / n;
  const CoplanarGrid g{n, n, h / 2, h / 2, Vec3(-R, -R, 0)};
  const CoplanarOperator op(g, rock);
  std::vector<char> active(static_cast<std::size_t>(g.size()));
  for (Index j = 0; j < n; ++j)
    for (Index i = 0; i < n; ++i) active[static_cast<std::size_t>(i + n * j)] = g.centre(i, j).norm() < R;
  const CoplanarOpeningSystem sys{&op, active};
  VecX rhs(g.size());
  for (Index k = 0; k < rhs.size(); ++k) rhs[k] = active[static_cast<std::size_t>(k)] ? -1e6 : 0.0;
  const GmresParams params{1e-10, 200, 5000};
  VecX d_jacobi, d_tile, d_one;
  const auto rj = gmres(sys, rhs, d_jacobi, params, JacobiPreconditioner(sys.diagonal()));
  const auto rt = gmres(sys, rhs, d_tile, params, CoplanarTilePreconditioner(sys, 8));
  const auto r1 = gmres(sys, rhs, d_one, params, CoplanarTilePreconditioner(sys, 1));
  REQUIRE(rj.converged);
  REQUIRE(rt.converged);
  REQUIRE(r1.converged);
  WARN("penny 64^2 GMRES iterations: Jacobi " << rj.iterations << ", 8x8 tiles " << rt.iterations);
  CHECK(r1.iterations == rj.iterations);  // tile 1 is Jacobi
  CHECK(rt.iterations < 0.7 * rj.iterations);
  CHECK((d_tile - d_jacobi).norm() <= 1e-8 * d_jacobi.norm());
  CHECK_THROWS_WITH(CoplanarTilePreconditioner(sys, 0),
                    "CoplanarTilePreconditioner: tile = 0 is outside [1, 64]");
}
