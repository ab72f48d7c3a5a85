#pragma once
/// \file
/// Sweeps over MPI ranks: `mpirun -n K example --figure F --out DIR` runs case i on rank i mod K and
/// gathers every case's rows on rank 0 in case order (the CSV is byte-identical to the serial run's
/// for any K). Compiled only with PROPPANT_HAVE_MPI (link the CMake target proppant::mpi); without
/// it this header is empty and sweeps use run_sweep() of proppant/io/sweep.hpp.
///
///     proppant::io::MpiSession mpi(argc, argv);          // MPI_Init ... MPI_Finalize
///     const auto report = proppant::io::run_sweep_mpi(spec, case_function);
///     if (mpi.rank() == 0) report.write(out / "sweep.csv", std::cerr);
///     return report.exit_status();                       // the same on every rank
#ifdef PROPPANT_HAVE_MPI

// The C API only: OpenMPI's and MPICH's deprecated C++ bindings do not compile with -Werror.
#ifndef OMPI_SKIP_MPICXX
#define OMPI_SKIP_MPICXX 1
#endif
#ifndef MPICH_SKIP_MPICXX
#define MPICH_SKIP_MPICXX 1
#endif
#include <mpi.h>

#include <limits>
#include <string>
#include <vector>

#include "proppant/io/sweep.hpp"

namespace proppant::io {

/// MPI_Init on construction (unless MPI is already initialised), MPI_Finalize on destruction.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv) {
    int init = 0;
    MPI_Initialized(&init);
    if (!init) {
      MPI_Init(&argc, &argv);
      owner_ = true;
    }
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  ~MpiSession() {
    int fin = 0;
    MPI_Finalized(&fin);
    if (owner_ && !fin) MPI_Finalize();
  }
  int rank() const {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
  }
  int size() const {
    int s = 0;
    MPI_Comm_size(MPI_COMM_WORLD, &s);
    return s;
  }

 private:
  bool owner_ = false;
};

namespace detail {
inline void mpi_check(int rc, const char* what) {
  if (rc != MPI_SUCCESS)
    throw IoError(std::string("run_sweep_mpi: ") + what + " failed (MPI error " + std::to_string(rc) + ")");
}
}  // namespace detail

/// Run the sweep over the ranks of `comm` and gather it on rank 0. Rank 0's report holds the CSV
/// and the failures; every rank's exit_status() is rank 0's (broadcast). Bad arguments (an empty
/// case list, more ranks than cases) throw InvalidParameter on every rank, before any case runs.
inline SweepReport run_sweep_mpi(const SweepSpec& spec, const SweepFunction& fn,
                                 MPI_Comm comm = MPI_COMM_WORLD) {
  spec.validate();
  int rank = 0, size = 0;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::string mine =
      serialize_sweep_results(run_sweep_share(spec, fn, sweep_share(spec.cases, rank, size)));
  const int n = static_cast<int>(mine.size());
  if (mine.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw IoError("run_sweep_mpi: rank " + std::to_string(rank) + "'s results exceed 2 GiB");
  std::vector<int> counts(rank == 0 ? static_cast<std::size_t>(size) : 0);
  detail::mpi_check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm), "MPI_Gather");
  std::vector<int> displs(counts.size());
  long total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    displs[r] = static_cast<int>(total);
    total += counts[r];
  }
  if (total > std::numeric_limits<int>::max())
    throw IoError("run_sweep_mpi: the gathered results exceed 2 GiB");
  std::string all(static_cast<std::size_t>(total), '\0');
  detail::mpi_check(
      MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), counts.data(), displs.data(), MPI_CHAR, 0, comm),
      "MPI_Gatherv");
  SweepReport report;
  int status = 0;
  if (rank == 0) {
    report = SweepReport(spec, deserialize_sweep_results(all));
    status = report.exit_status();
  }
  detail::mpi_check(MPI_Bcast(&status, 1, MPI_INT, 0, comm), "MPI_Bcast");
  if (rank != 0 && status != 0) report = SweepReport::failed_elsewhere(spec);
  return report;
}

}  // namespace proppant::io

#endif  // PROPPANT_HAVE_MPI
