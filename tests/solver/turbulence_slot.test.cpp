// The turbulence slot of ResolvedSolver (argument 5): laminar by default with the very flow type
// of the four-argument solver; with cfd::KEpsilon the coupled run of a 3D periodic channel with
// one moving particle has the mean flow of the flow engine alone (the eddy viscosity enters the
// momentum solve as in the engine), and a checkpoint restart continues bitwise (k, epsilon
// included). Reference for the engine alone: the KEpsilon channel of tests/cfd/turbulence.test.cpp
// (Moser, Kim & Mansour 1999 at Re_tau 590, u_tau within 3 %).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "proppant/cfd/turbulence/k_epsilon.hpp"
#include "proppant/solver.hpp"

using namespace proppant;

namespace {

// The channel of tests/cfd/turbulence.test.cpp in 3D: half height h = 1, rho = 1,
// nu = 1 / Re_tau (Re_tau 587.19 nominal), walls normal to y at 0 and 2, periodic x and z,
// FlowRateControl at the DNS's U_b+ = 18.654; cubic cells of 0.1 (20 across: y1+ ~ 29, in the
// wall function's log layer), 16 x 20 x 8 cells.
constexpr double re_tau = 587.19, ub = 18.654, cell = 0.1;
const std::array<Index, 3> cells{16, 20, 8};

geometry::Box channel_box() {
  return geometry::Box(
      {Vec3(cells[0] * cell, cells[1] * cell, cells[2] * cell),
       cells,
       {geometry::BoxAxis::periodic, geometry::BoxAxis::walls, geometry::BoxAxis::periodic}});
}

cfd::FlowParams flow_params() {
  cfd::FlowParams fp;
  fp.density = 1.0;
  fp.max_time_step = 0.02;
  return fp;
}

// The start of run_turbulent_channel_with (cfd/turbulence/channel.hpp): 1/7 power law at U_b,
// k and epsilon of a log layer (u_tau = 1).
template <class Flow>
void initialise(Flow& flow) {
  flow.set_drive(cfd::FlowRateControl{0, ub});
  flow.set_velocity([](const Vec3& x) {
    const double yw = std::min(x[1], 2.0 - x[1]);
    return Vec3(ub * 8.0 / 7.0 * std::pow(std::max(yw, 1e-6), 1.0 / 7.0), 0.0, 0.0);
  });
  if constexpr (requires { flow.turbulence().kinetic_energy(); })
    flow.turbulence().set_state([](const Vec3& x) {
      const double yw = std::min(x[1], 2.0 - x[1]);
      const double c_mu = 0.09, kappa = 0.41;
      const double k = std::max(1.0 - yw, 0.2) / std::sqrt(c_mu);
      const double l = std::max(kappa * yw * (1.0 - yw), 0.05);
      return cfd::KEpsilonValue{k, std::pow(c_mu, 0.75) * k * std::sqrt(k) / l};
    });
}

template <class T>
using ChannelSolver =
    ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>, geometry::Box, T>;

// One neutrally buoyant sphere of 4 cells per diameter on the centre plane, moving with the flow.
template <class T>
ChannelSolver<T> make_coupled(T closure = T{}) {
  typename ChannelSolver<T>::Params p;
  p.flow = flow_params();
  p.dem.time_step = 2e-3;
  p.dem.gravity = Vec3::Zero();
  p.dem.time_step_check = dem::TimeStepCheck::allow_unsafe;  // one sphere, no contact
  p.lubrication.enabled = false;
  dem::Material m;
  m.density = 1.0;
  ChannelSolver<T> s(channel_box(), rheology::Newtonian({1.0 / re_tau}), {m}, p, dem::HertzMindlin{},
                     std::move(closure));
  initialise(s.flow());
  dem::ParticleSpec sp;
  sp.position = Vec3(0.4, 1.0, 0.4);
  sp.velocity = Vec3(1.1 * ub, 0.0, 0.0);
  sp.radius = 2.0 * cell;
  s.add_particle(sp);
  return s;
}

// The plane (x-z) mean of u at the cell centres of each row j.
template <class Flow>
std::vector<double> mean_profile(const Flow& flow) {
  std::vector<double> u(static_cast<std::size_t>(cells[1]), 0.0);
  for (Index j = 0; j < cells[1]; ++j) {
    double s = 0.0;
    for (Index k = 0; k < cells[2]; ++k)
      for (Index i = 0; i < cells[0]; ++i) s += flow.cell_velocity(i, j, k)[0];
    u[static_cast<std::size_t>(j)] = s / static_cast<double>(cells[0] * cells[2]);
  }
  return u;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double e = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) e = std::max(e, std::abs(a[j] - b[j]) / std::abs(b[j]));
  return e;
}

std::string bytes_of(const std::filesystem::path& f) {
  std::ifstream is(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("The laminar turbulence slot is the four-argument solver", "[solver][turbulence]") {
  using Laminar =
      ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>, geometry::Box>;
  STATIC_REQUIRE(std::is_same_v<Laminar, ChannelSolver<cfd::NoTurbulence>>);
  STATIC_REQUIRE(std::is_same_v<Laminar::Flow, cfd::IncompressibleFlow<rheology::Newtonian>>);
  STATIC_REQUIRE(!Laminar::turbulent);
  STATIC_REQUIRE(ChannelSolver<cfd::KEpsilon>::turbulent);
  STATIC_REQUIRE(std::is_same_v<ChannelSolver<cfd::KEpsilon>::Flow,
                                cfd::IncompressibleFlow<rheology::Newtonian, cfd::KEpsilon>>);
  CHECK(Laminar::name() == "ResolvedSolver<Newtonian, HertzMindlin, DirectForcing, Box>");
  CHECK(ChannelSolver<cfd::KEpsilon>::name() ==
        "ResolvedSolver<Newtonian, HertzMindlin, DirectForcing, Box, KEpsilon>");
}

TEST_CASE("A coupled turbulent channel with a moving particle has the flow engine's mean flow",
          "[solver][turbulence]") {
  // Both runs start from the same state and run to the same time T = 8 h/u_tau (past the
  // initial transient: u_tau within 0.5 % of its steady value, measured); the coupled run's dt
  // is the coupling plan's (N dt_DEM), the engine's its own adaptive step, so the two agree
  // only as far as their time integration does (first order in the k-eps coupling) and the
  // particle's disturbance allows. The sphere fills 0.82 % of the box volume: the tolerance,
  // 1 % on u_tau and on the plane-mean u of every row, is of that size. The laminar coupled
  // run at the same bulk velocity misses both by far (the check can fail).
  const double t_end = 8.0;
  ChannelSolver<cfd::KEpsilon> coupled = make_coupled<cfd::KEpsilon>();
  coupled.run(t_end);
  const geometry::Box box = channel_box();
  cfd::IncompressibleFlow<rheology::Newtonian, cfd::KEpsilon> alone(
      box.grid(), box.boundary(), rheology::Newtonian({1.0 / re_tau}), flow_params(), {}, cfd::KEpsilon());
  initialise(alone);
  alone.advance_to(coupled.time());
  REQUIRE(std::abs(alone.time() - coupled.time()) < 1e-9);

  const auto& P = coupled.particles();
  REQUIRE(P.size() == 1);
  const double travelled = coupled.time() * P.velocity[0].x();
  INFO("particle at " << P.position[0].transpose() << ", u_p " << P.velocity[0].transpose());
  CHECK(P.velocity[0].x() > 0.8 * ub);  // it moves with the core flow

  const double ut_c = std::sqrt(coupled.flow().driving_pressure_gradient()[0]);
  const double ut_a = std::sqrt(alone.driving_pressure_gradient()[0]);
  const auto uc = mean_profile(coupled.flow()), ua = mean_profile(alone);
  const double du = max_relative_difference(uc, ua);
  INFO("u_tau coupled " << ut_c << ", alone " << ut_a << "; max row difference " << du << "; steps "
                        << coupled.steps() << " vs " << alone.steps() << "; particle travelled "
                        << travelled);
  CHECK(std::abs(ut_c / ut_a - 1.0) < 0.01);
  CHECK(du < 0.01);
  // The engine alone is the verified channel: u_tau within 3 % of the DNS's 1 (plus the transient).
  CHECK(std::abs(ut_a - 1.0) < 0.04);
  // k and epsilon evolved in the coupled run as in the engine (wall-adjacent row, plane means).
  double kc = 0, ka = 0;
  for (Index k = 0; k < cells[2]; ++k)
    for (Index i = 0; i < cells[0]; ++i) {
      kc += coupled.turbulence().kinetic_energy(i, 0, k);
      ka += alone.turbulence().kinetic_energy(i, 0, k);
    }
  INFO("wall-row k coupled " << kc << ", alone " << ka);
  CHECK(std::abs(kc / ka - 1.0) < 0.02);

  // Negative control: the laminar coupled solver at the same bulk velocity and time.
  ChannelSolver<cfd::NoTurbulence> laminar = make_coupled<cfd::NoTurbulence>();
  laminar.run(t_end);
  const double ut_l = std::sqrt(std::max(laminar.flow().driving_pressure_gradient()[0], 0.0));
  const double dl = max_relative_difference(mean_profile(laminar.flow()), ua);
  INFO("laminar u_tau " << ut_l << ", max row difference " << dl);
  CHECK(std::abs(ut_l / ut_a - 1.0) > 0.1);
  CHECK(dl > 0.05);
}

TEST_CASE("A turbulent coupled run restarted from its checkpoint continues bitwise (k, epsilon included)",
          "[solver][turbulence][checkpoint]") {
  const auto dir = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "checkpoint" / "turbulence_slot";
  std::filesystem::create_directories(dir);
  ChannelSolver<cfd::KEpsilon> a = make_coupled<cfd::KEpsilon>();
  for (int n = 0; n < 6; ++n) a.step();
  a.save(dir / "half.bin");
  const double k_half = a.turbulence().kinetic_energy(3, 1, 2);
  for (int n = 0; n < 6; ++n) a.step();
  a.save(dir / "uninterrupted.bin");
  REQUIRE(a.turbulence().kinetic_energy(3, 1, 2) != k_half);  // k moved in the second half

  ChannelSolver<cfd::KEpsilon> b = make_coupled<cfd::KEpsilon>();
  b.step();  // some other state, replaced by the load
  b.load(dir / "half.bin");
  CHECK(b.steps() == 6);
  CHECK(b.turbulence().kinetic_energy(3, 1, 2) == k_half);
  for (int n = 0; n < 6; ++n) b.step();
  b.save(dir / "resumed.bin");
  CHECK(bytes_of(dir / "resumed.bin") == bytes_of(dir / "uninterrupted.bin"));
  for (Index j = 0; j < cells[1]; ++j)
    CHECK(b.turbulence().dissipation(5, j, 3) == a.turbulence().dissipation(5, j, 3));
  CHECK(b.particles().position[0] == a.particles().position[0]);

  // A laminar solver refuses the turbulent checkpoint (another composition).
  ChannelSolver<cfd::NoTurbulence> c = make_coupled<cfd::NoTurbulence>();
  CHECK_THROWS_AS(c.load(dir / "half.bin"), IoError);
  // So does a KEpsilon of other constants (the closure's digest).
  cfd::KEpsilon::Params other;
  other.c1 = 1.45;
  typename ChannelSolver<cfd::KEpsilon>::Params p = a.params();
  dem::Material m;
  m.density = 1.0;
  ChannelSolver<cfd::KEpsilon> d(channel_box(), rheology::Newtonian({1.0 / re_tau}), {m}, p,
                                 dem::HertzMindlin{}, cfd::KEpsilon(other));
  dem::ParticleSpec sp;
  sp.position = Vec3(0.4, 1.0, 0.4);
  sp.radius = 2.0 * cell;
  d.add_particle(sp);
  CHECK_THROWS_AS(d.load(dir / "half.bin"), IoError);
}

namespace {

// The sections of checkpoint `from` rewritten to `to` with the same header, the "dem" section cut
// to half its bytes (its checksum recomputed, so only the DEM's own reader can refuse it).
template <class S>
void write_with_truncated_dem(const S& s, const std::filesystem::path& from,
                              const std::filesystem::path& to) {
  const io::CheckpointReader r(from, S::checkpoint_kind(), s.configuration_digest());
  io::CheckpointWriter w(to, S::checkpoint_kind(), s.configuration_digest());
  for (const char* name : {"configuration", "solver", "flow", "dem", "coupling"}) {
    REQUIRE(r.has(name));
    std::string body;
    r.section(name, [&](io::BinaryIn& in) {
      body.assign(in.remaining(), '\0');
      in.read_array(body.data(), body.size());
    });
    if (std::string(name) == "dem") body.resize(body.size() / 2);
    w.section(name, [&](io::BinaryOut& o) { o.write_array(body.data(), body.size()); });
  }
  w.commit();
}

}  // namespace

TEST_CASE("A refused turbulent checkpoint names the mismatch and leaves the solver bitwise as it was",
          "[solver][turbulence][checkpoint]") {
  const auto dir = std::filesystem::path(PROPPANT_TEST_OUTPUT_DIR) / "checkpoint" / "turbulence_refusal";
  std::filesystem::create_directories(dir);
  // a takes the refused loads; b, built and stepped the same way, is never touched.
  ChannelSolver<cfd::KEpsilon> a = make_coupled<cfd::KEpsilon>();
  ChannelSolver<cfd::KEpsilon> b = make_coupled<cfd::KEpsilon>();
  for (int n = 0; n < 4; ++n) {
    a.step();
    b.step();
  }
  auto same_as_untouched = [&](const std::string& tag) {
    a.save(dir / (tag + "_a.bin"));
    b.save(dir / (tag + "_b.bin"));
    CHECK(a.steps() == b.steps());
    CHECK(bytes_of(dir / (tag + "_a.bin")) == bytes_of(dir / (tag + "_b.bin")));
    for (int n = 0; n < 3; ++n) {  // and the next steps are the untouched copy's, bit for bit
      a.step();
      b.step();
    }
    a.save(dir / (tag + "_a_next.bin"));
    b.save(dir / (tag + "_b_next.bin"));
    CHECK(bytes_of(dir / (tag + "_a_next.bin")) == bytes_of(dir / (tag + "_b_next.bin")));
    CHECK(a.turbulence().kinetic_energy(3, 1, 2) == b.turbulence().kinetic_energy(3, 1, 2));
    CHECK(a.particles().position[0] == b.particles().position[0]);
  };

  SECTION("a checkpoint of other closure constants is refused naming them, before any state is read") {
    // Written by a solver of C_mu 0.1 (else identical) after 7 steps: another clock, other fields.
    cfd::KEpsilon::Params other;
    other.c_mu = 0.1;
    auto d = make_coupled<cfd::KEpsilon>(cfd::KEpsilon(other));
    for (int n = 0; n < 7; ++n) d.step();
    d.save(dir / "other_c_mu.bin");
    CHECK(d.configuration_digest() != a.configuration_digest());  // the closure's constants are in it
    std::string message;
    try {
      a.load(dir / "other_c_mu.bin");
    } catch (const IoError& e) {
      message = e.what();
    }
    INFO(message);
    CHECK(message.find("KEpsilon c_mu: 0.10000000000000001 in the checkpoint, 0.089999999999999997 in this "
                       "solver") != std::string::npos);
    CHECK(message.find("c1") == std::string::npos);  // only the mismatch is named
    CHECK(a.steps() == 4);
    same_as_untouched("constants");
  }

  SECTION("a checkpoint refused by the DEM's section after the flow's was read puts the state back") {
    // Same configuration, 7 steps, its DEM section cut: the header and checksums pass, the flow
    // section is read, the DEM's reader runs out of bytes.
    ChannelSolver<cfd::KEpsilon> e = make_coupled<cfd::KEpsilon>();
    for (int n = 0; n < 7; ++n) e.step();
    e.save(dir / "seven.bin");
    write_with_truncated_dem(e, dir / "seven.bin", dir / "cut_dem.bin");
    CHECK_THROWS_AS(a.load(dir / "cut_dem.bin"), IoError);
    CHECK(a.steps() == 4);
    same_as_untouched("cut_dem");
    // The intact file loads (the cut one differed only in its DEM section).
    a.load(dir / "seven.bin");
    CHECK(a.steps() == 7);
  }
}
