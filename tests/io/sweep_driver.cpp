// The sweep runner's test driver and the pattern studies follow: a toy sweep over a grid of
// particle diameters and solid fractions, each case a closed form (Stokes terminal velocity,
// Richardson-Zaki hindered settling with n = 4.65) plus a seeded Monte Carlo mean over a
// log-normal diameter spread (the work, and the proof that each case carries its own seed).
//
//   sweep_driver --cases 40 --samples 200000 --jobs 2 --out DIR          (processes)
//   mpirun -n 2 sweep_driver_mpi --cases 40 --out DIR                    (built with MPI)
//
// writes DIR/sweep.csv; --fail-case I makes case I throw (reported, exit status 1); --die-case I
// makes case I end its process (with --jobs: that worker's cases are reported as without result).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/args.hpp"
#include "common/run_guarded.hpp"
#include "proppant/io/mpi_sweep.hpp"
#include "proppant/io/sweep.hpp"

namespace {

constexpr double g = 9.81, rho_p = 2650.0, rho_f = 1000.0, mu = 1e-3;

double stokes_velocity(double d) { return (rho_p - rho_f) * g * d * d / (18.0 * mu); }

}  // namespace

int main(int argc, char** argv) {
  return proppant::examples::run_guarded([&]() -> int {
#ifdef PROPPANT_HAVE_MPI
    proppant::io::MpiSession mpi(argc, argv);
    const char* program = "sweep_driver_mpi";
#else
    const char* program = "sweep_driver";
#endif
    int cases = 40, samples = 200000, jobs = 1, fail_case = -1, die_case = -1, seed = 7, sweeps = 1;
    std::string out = "sweep_out";
    proppant::examples::Args args(program, "Toy sweep: Stokes / Richardson-Zaki over a (d, c) grid");
    args.integer("--cases", cases, "number of cases (8 diameters per solid fraction)", 0, 100000)
        .integer("--samples", samples, "Monte Carlo samples per case", 1, 100000000)
        .integer("--jobs", jobs, "worker processes (without MPI)", -1000, 1000)
        .integer("--fail-case", fail_case, "index of a case that throws (-1: none)", -1, 100000)
        .integer("--die-case", die_case, "index of a case that kills its process (-1: none)", -1, 100000)
        .integer("--seed", seed, "base seed", 0, 1000000)
        .integer("--sweeps", sweeps, "sweeps run one after another (base seeds seed, seed + 1, ...)", 1, 10)
        .text("--out", out, "output directory");
    args.parse(argc, argv);

    int status = 0;
    for (int sweep = 0; sweep < sweeps; ++sweep) {
      const std::string name = sweeps == 1 ? "sweep.csv" : "sweep_" + std::to_string(sweep) + ".csv";
      proppant::io::SweepSpec spec{{"case", "d", "c", "v_stokes", "v_hindered", "v_mc"},
                                   static_cast<std::size_t>(cases),
                                   static_cast<std::uint64_t>(seed + sweep)};
      const auto fn = [&](const proppant::io::SweepCase& k) -> proppant::io::SweepRows {
        if (static_cast<long>(k.index) == fail_case)
          throw proppant::InvalidParameter("toy case: c out of range (requested failure)");
        if (static_cast<long>(k.index) == die_case) std::_Exit(9);  // a crash, not an exception
        const double d = 1e-4 * static_cast<double>(1 + k.index % 8);
        const double c = 0.05 * static_cast<double>(k.index / 8);
        const double hind = std::pow(1.0 - c, 4.65);
        std::mt19937_64 rng(k.seed);
        std::lognormal_distribution<double> spread(0.0, 0.2);
        double sum = 0;
        for (int s = 0; s < samples; ++s) sum += stokes_velocity(d * spread(rng));
        return {{static_cast<double>(k.index), d, c, stokes_velocity(d), stokes_velocity(d) * hind,
                 hind * sum / samples}};
      };

#ifdef PROPPANT_HAVE_MPI
      const auto report = proppant::io::run_sweep_mpi(spec, fn);
      if (mpi.rank() == 0) report.write(std::filesystem::path(out) / name, std::cerr);
#else
      proppant::io::SweepOptions opt;
      opt.processes = jobs;
      opt.argv.assign(argv, argv + argc);
      const auto report = proppant::io::run_sweep(spec, fn, opt);
      report.write(std::filesystem::path(out) / name, std::cerr);
#endif
      status = std::max(status, report.exit_status());
    }
    return status;
  });
}
