// Instruction-count and CPU driver for the cases of bench_coupling_overhead (the machine is
// shared and noisy: callgrind's instruction counts are noise-free).
//   coupling_step_ir CASE [STEPS]   CASE in {bare_slot, bare_3d_slot, df_slot, fd_slot,
//                                            bare_cube, bare_3d_cube, df_cube, fd_cube}
// One warm-up step (plans, covers), then STEPS (default 3) measured steps, each bracketed by
// CALLGRIND_TOGGLE_COLLECT (a no-op outside valgrind). Instructions per step:
//   valgrind --tool=callgrind --collect-atstart=no ./coupling_step_ir df_slot 1
// and read "Collected" (or callgrind_annotate). CPU: prints the median process CPU time per
// step (std::clock) over the STEPS steps.
#include <valgrind/callgrind.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "coupling_cases.hpp"

using namespace proppant;
using namespace proppant::bench_cases;

namespace {
int run(const std::function<void()>& step, int steps, const char* name) {
  step();  // warm-up
  std::vector<double> t;
  for (int n = 0; n < steps; ++n) {
    const std::clock_t a = std::clock();
    CALLGRIND_TOGGLE_COLLECT;
    step();
    CALLGRIND_TOGGLE_COLLECT;
    t.push_back(static_cast<double>(std::clock() - a) / CLOCKS_PER_SEC);
  }
  std::sort(t.begin(), t.end());
  std::printf("%s: %d steps, median CPU %.4f s per step\n", name, steps, t[t.size() / 2]);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CASE [STEPS]\n", argv[0]);
    return 2;
  }
  const std::string c = argv[1];
  const int steps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const bool slot = c.size() > 5 && c.substr(c.size() - 5) == "_slot";
  if (c == "bare_slot" || c == "bare_cube" || c == "bare_3d_slot" || c == "bare_3d_cube") {
    BareFlow flow = make_bare(slot, c.rfind("bare_3d", 0) == 0);
    return run([&] { flow.step(bare_dt); }, steps, c.c_str());
  }
  if (c == "df_slot" || c == "df_cube") {
    DF s = make_case<DF>(slot);
    return run([&] { s.step(); }, steps, c.c_str());
  }
  if (c == "fd_slot" || c == "fd_cube") {
    FD s = make_case<FD>(slot);
    const int rc = run([&] { s.step(); }, steps, c.c_str());
    std::printf("%s: momentum CG iterations in the last step %d (3 components)\n", c.c_str(),
                s.flow().last_step().momentum_iterations);
    const Vec3 f = s.dem().particles().external_force[0], t = s.dem().particles().external_torque[0];
    std::printf("%s: particle 0 force %.17g %.17g %.17g N, torque %.17g %.17g %.17g N m\n", c.c_str(), f.x(),
                f.y(), f.z(), t.x(), t.y(), t.z());
    return rc;
  }
  std::fprintf(stderr, "unknown case '%s'\n", c.c_str());
  return 2;
}
