#pragma once
/// \file
/// The checkpoint observer: writes the whole coupled state (ResolvedSolver::save,
/// solver/detail/solver_checkpoint.hpp) every k steps to one file, replaced atomically (the
/// writer fills "<file>.tmp" and renames it), so a run killed at any moment, SIGKILL included,
/// leaves the last complete checkpoint. Resume with
///
///     Solver s(same geometry, fluid, materials, params);   // the same configuration
///     s.load(file);                                         // IoError if it is not
///     s.run(t_end, observers);                              // bitwise the uninterrupted run
///
/// Decided from the solver's step count alone (a step count that is a multiple of k, step 0
/// excluded), so the observer carries nothing a resumed run would need.
/// Tested: tests/solver/checkpoint.test.cpp (in-process restart, IoError cases) and
/// tests/solver/sigkill_resume.sh (a process killed with SIGKILL at a random step, 10 trials).

#include <filesystem>
#include <utility>

#include "proppant/core/error.hpp"

namespace proppant::solver {

class Checkpoint {
 public:
  /// \param file the checkpoint file (its folder is created)
  /// \param every_steps write when steps() is a multiple of this, [1, inf)
  Checkpoint(std::filesystem::path file, long every_steps) : file_(std::move(file)), every_(every_steps) {
    if (every_steps < 1)
      throw_invalid("solver::Checkpoint", "every_steps", static_cast<double>(every_steps), "[1, inf)");
    if (file_.empty()) throw InvalidParameter("solver::Checkpoint: the file name must not be empty");
  }
  template <class S>
  void operator()(const S& s, double) {
    if (s.steps() > 0 && s.steps() % every_ == 0) {
      s.save(file_);
      last_ = s.steps();
    }
  }
  const std::filesystem::path& file() const { return file_; }
  /// Step count of the last checkpoint this observer wrote (-1: none yet).
  long last_written() const { return last_; }

 private:
  std::filesystem::path file_;
  long every_;
  long last_ = -1;
};

}  // namespace proppant::solver
