// The pair pass (dem/detail/pair_pass.hpp): the one source of the pair kinematics, force and
// torque, instantiated on one contact (double) and on two SSE2 lanes, must give the same bits;
// and pass 1 must find exactly the touching entries.
#include <catch2/catch.hpp>

#include <vector>

#include "proppant/dem.hpp"

using namespace proppant;
using namespace proppant::dem;

namespace {
struct RandomPairs {
  std::vector<Vec3> x, v, w, F, T, hist;
  std::vector<double> r, im;
  std::vector<Index> mat;
  NeighbourList list;
};

// 2 n spheres in touching pairs (2k, 2k+1), random normals, velocities and spins, a random
// history; periodic box so that some pairs touch across a face.
RandomPairs make_pairs(int n, std::uint64_t seed, const Domain& dom) {
  RandomPairs p;
  Rng rng(seed);
  const double r = 2e-4;
  for (int k = 0; k < n; ++k) {
    const Vec3 c = rng.uniform_in_box(dom.lo(), dom.hi());
    Vec3 nrm(rng.normal(), rng.normal(), rng.normal());
    nrm.normalize();
    const double gap = 2 * r - rng.uniform(0.0, 0.05) * r;
    Vec3 a = c + 0.5 * gap * nrm, b = c - 0.5 * gap * nrm;
    dom.wrap(a);
    dom.wrap(b);
    for (const Vec3& q : {a, b}) {
      p.x.push_back(q);
      p.v.push_back(Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)));
      p.w.push_back(Vec3(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50)));
      p.r.push_back(r);
      p.im.push_back(1.0 / 8.9e-8);
      p.mat.push_back(0);
      p.F.push_back(Vec3::Zero());
      p.T.push_back(Vec3::Zero());
    }
  }
  p.list.build(p.x, p.r, dom, 0.5 * r);
  p.hist.assign(p.list.neighbour.size(), Vec3::Zero());
  for (auto& h : p.hist)
    h = Vec3(rng.uniform(-1e-7, 1e-7), rng.uniform(-1e-7, 1e-7), rng.uniform(-1e-7, 1e-7));
  return p;
}

dem::detail::PairPassData view(RandomPairs& p, const PairMaterial& pm, bool periodic) {
  return {p.x.data(),   p.v.data(), p.w.data(), p.r.data(), p.im.data(),
          p.mat.data(), p.F.data(), p.T.data(), &p.list,    p.hist.data(),
          &pm,          1,          periodic,   4e-6,       0.1};
}
}  // namespace

#if defined(__SSE2__)
TEST_CASE("The pair kinematics and force on two SSE2 lanes give the bits of the one-contact lane",
          "[dem][pair_pass]") {
  const Domain dom(Vec3::Zero(), Vec3::Constant(3e-3),
                   {Boundary::periodic, Boundary::periodic, Boundary::open});
  const PairMaterial pm =
      pair_material(Material{5e6, 0.06, 2650, 0.9, 0.5}, Material{5e6, 0.06, 2650, 0.9, 0.5});
  for (auto nf : {NormalForce::allow_tensile, NormalForce::clamp_at_zero}) {
    const HertzMindlin law(HertzMindlin::Params{.normal_force = nf});
    RandomPairs a = make_pairs(300, 5, dom), b = a;
    auto da = view(a, pm, true), db = view(b, pm, true);
    std::vector<dem::detail::TouchEntry> ta, tb;
    const std::size_t na = dem::detail::find_touching(da, a.x.size(), ta);
    REQUIRE(dem::detail::find_touching(db, b.x.size(), tb) == na);
    REQUIRE(na >= 250);  // most generated pairs touch (a few may be non-neighbours of the list)
    dem::detail::DemMonitor ma, mb;
    const double r0 = 2e-4, reff = r0 * r0 / (r0 + r0), meff = 1.0 / (a.im[0] + a.im[0]);
    std::size_t c = 0;
    for (; c + 1 < na; c += 2) {
      const std::size_t is[2] = {std::size_t(ta[c].i), std::size_t(ta[c + 1].i)};
      const std::size_t es[2] = {std::size_t(ta[c].e), std::size_t(ta[c + 1].e)};
      const std::size_t js[2] = {std::size_t(a.list.neighbour[es[0]]), std::size_t(a.list.neighbour[es[1]])};
      const double rmin[2] = {r0, r0};
      using dem::detail::splat;
      using dem::detail::Sse2;
      dem::detail::contact_block<Sse2>(law, pm, da, is, js, es, splat<Sse2>(r0), splat<Sse2>(r0),
                                       splat<Sse2>(2 * r0), splat<Sse2>(reff), splat<Sse2>(meff),
                                       splat<Sse2>(0.1 * r0), rmin, ma);
      for (int q = 0; q < 2; ++q) {
        const std::size_t i = is[q], j = js[q], e = es[q];
        const double rm = r0;
        dem::detail::contact_block<double>(law, pm, db, &i, &j, &e, r0, r0, 2 * r0, reff, meff, 0.1 * r0, &rm,
                                           mb);
      }
    }
    bool same = true;
    for (std::size_t k = 0; k < a.x.size(); ++k) same = same && a.F[k] == b.F[k] && a.T[k] == b.T[k];
    for (std::size_t k = 0; k < a.hist.size(); ++k) same = same && a.hist[k] == b.hist[k];
    CHECK(same);
    // the contacts did something: forces, torques and histories moved away from the start
    CHECK(a.F[std::size_t(ta[0].i)].norm() > 0);
    CHECK(a.T[std::size_t(ta[0].i)].norm() > 0);
  }
}
#endif

TEST_CASE("Pass 1 keeps exactly the touching list entries and clears the history of the others",
          "[dem][pair_pass]") {
  const Domain dom(Vec3::Zero(), Vec3::Constant(3e-3),
                   {Boundary::periodic, Boundary::open, Boundary::periodic});
  const PairMaterial pm = pair_material(Material{}, Material{});
  RandomPairs p = make_pairs(200, 9, dom);
  // move every fourth sphere away a little so that some list entries do not touch
  for (std::size_t k = 0; k < p.x.size(); k += 4) p.x[k] += Vec3(1e-5, 0, 0);
  auto d = view(p, pm, true);
  const auto before = p.hist;
  std::vector<dem::detail::TouchEntry> t;
  const std::size_t nc = dem::detail::find_touching(d, p.x.size(), t);
  std::size_t touching = 0;
  for (std::size_t i = 0; i < p.x.size(); ++i)
    for (auto e = std::size_t(p.list.offset[i]); e < std::size_t(p.list.offset[i + 1]); ++e) {
      const auto j = std::size_t(p.list.neighbour[e]);
      const bool touch = dom.separation(p.x[i], p.x[j]).norm() < p.r[i] + p.r[j];
      touching += touch ? 1 : 0;
      CHECK(p.hist[e] == (touch ? before[e] : Vec3::Zero()));
    }
  CHECK(nc == touching);
  CHECK(nc < p.list.neighbour.size());
  CHECK(nc > 100);
}
