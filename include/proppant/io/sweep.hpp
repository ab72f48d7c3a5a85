#pragma once
/// \file
/// Sweeps of independent cases (a figure's parameter grid x seeds), MPI-free core.
///
/// A sweep is a column list and a number of cases; a case function maps one SweepCase (its index
/// and its own seed) to CSV rows. The cases are split round-robin over W workers (worker w runs
/// cases w, w + W, ...); each result is kept with its case index, and the gathered CSV holds the
/// rows in case order, so it is byte-identical for any worker count as long as the case function
/// depends only on its SweepCase. A case that throws (or returns a row of the wrong width) is kept
/// as a SweepError with its index and message, never dropped; SweepReport::exit_status() is then 1.
///
/// Runners: run_sweep() runs the cases in this process one after another, or, with
/// SweepOptions::processes = K > 1, in K worker processes: each is this executable run again
/// (posix_spawn of /proc/self/exe with the same argv) with PROPPANT_SWEEP_WORKER=w/K/S:file in its
/// environment; it re-parses its command line, builds the same sweeps, skips the program's other
/// run_sweep() calls (empty reports, nothing written), runs its share of sweep number S, writes the
/// results to `file` and exits inside run_sweep(). So main() must not write files before its
/// sweeps unless in_sweep_worker() is false. Processes, not threads: the engines keep state
/// that is not thread-safe (FFTW planning, OpenMP pools), and a crashed case cannot take the parent
/// with it. MPI ranks: proppant/io/mpi_sweep.hpp (compiled only with PROPPANT_HAVE_MPI).

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "proppant/core/error.hpp"

namespace proppant::io {

/// One case of a sweep: its index in [0, cases) and its own seed (case_seed(base_seed, index)).
struct SweepCase {
  std::size_t index = 0;
  std::uint64_t seed = 0;
};

/// The rows one case contributes to the gathered CSV (each as wide as the column list).
using SweepRows = std::vector<std::vector<double>>;
using SweepFunction = std::function<SweepRows(const SweepCase&)>;

/// The seed of case `index`: splitmix64 of base_seed and index, independent of who runs the case.
inline std::uint64_t case_seed(std::uint64_t base_seed, std::size_t index) {
  std::uint64_t z = base_seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// What to sweep: the CSV columns and the number of cases.
struct SweepSpec {
  std::vector<std::string> columns;
  std::size_t cases = 0;
  std::uint64_t base_seed = 0;

  void validate() const {
    if (columns.empty())
      throw InvalidParameter("SweepSpec: columns is empty; at least one column is required");
    if (cases == 0)
      throw InvalidParameter("SweepSpec: cases = 0: the case list is empty; at least one case is required");
  }
};

/// The outcome of one case: its CSV text (rows, newline-terminated) or its error message.
struct SweepResult {
  std::size_t index = 0;
  bool ok = true;
  std::string text;
};

/// A case that failed: its index and what it threw.
struct SweepError {
  std::size_t index = 0;
  std::string message;
};

/// Row text as CsvWriter writes it: shortest round-trip decimals, ',' separated, '\n' ended.
inline std::string format_sweep_row(const std::vector<double>& values) {
  std::string s;
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) s += ',';
    const auto r = std::to_chars(buf, buf + sizeof buf, values[i]);
    s.append(buf, r.ptr);
  }
  s += '\n';
  return s;
}

/// Run one case and catch what it throws: the result carries rows or the error message.
inline SweepResult run_sweep_case(const SweepSpec& spec, const SweepFunction& fn, std::size_t index) {
  SweepResult r;
  r.index = index;
  try {
    const SweepRows rows = fn(SweepCase{index, case_seed(spec.base_seed, index)});
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k].size() != spec.columns.size()) {
        throw InvalidParameter("sweep: row " + std::to_string(k) + " has " + std::to_string(rows[k].size()) +
                               " values for " + std::to_string(spec.columns.size()) + " columns");
      }
      r.text += format_sweep_row(rows[k]);
    }
  } catch (const std::exception& e) {
    r.ok = false;
    r.text = e.what();
  } catch (...) {
    r.ok = false;
    r.text = "unknown exception (not derived from std::exception)";
  }
  return r;
}

/// The cases worker `worker` of `workers` runs: worker, worker + workers, ... (round-robin, so
/// that a grid whose cost grows along the index is shared evenly).
inline std::vector<std::size_t> sweep_share(std::size_t cases, int worker, int workers) {
  if (workers < 1)
    throw InvalidParameter("sweep: workers = " + std::to_string(workers) + "; valid: an integer >= 1");
  if (worker < 0 || worker >= workers)
    throw InvalidParameter("sweep: worker = " + std::to_string(worker) + "; valid: [0, " +
                           std::to_string(workers - 1) + "]");
  if (static_cast<std::size_t>(workers) > cases) {
    throw InvalidParameter("sweep: " + std::to_string(workers) + " workers (ranks or processes) for " +
                           std::to_string(cases) + " cases; valid: 1 to " + std::to_string(cases) +
                           " workers (more would idle)");
  }
  std::vector<std::size_t> out;
  for (std::size_t i = static_cast<std::size_t>(worker); i < cases; i += static_cast<std::size_t>(workers))
    out.push_back(i);
  return out;
}

/// Results as bytes (a worker's share sent to the gatherer): per result "index ok bytes\n" + text.
inline std::string serialize_sweep_results(const std::vector<SweepResult>& results) {
  std::string s;
  for (const auto& r : results) {
    s += std::to_string(r.index) + ' ' + (r.ok ? '1' : '0') + ' ' + std::to_string(r.text.size()) + '\n';
    s += r.text;
  }
  return s;
}

/// The inverse of serialize_sweep_results(). With `keep_complete` a truncated last record (a
/// worker killed while writing) is dropped instead of being an IoError.
inline std::vector<SweepResult> deserialize_sweep_results(const std::string& bytes,
                                                          bool keep_complete = false) {
  std::vector<SweepResult> out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos && keep_complete) break;
    if (eol == std::string::npos) throw IoError("sweep: truncated result header in a worker's output");
    std::istringstream head(bytes.substr(pos, eol - pos));
    SweepResult r;
    int ok = 0;
    std::size_t n = 0;
    const bool good = static_cast<bool>(head >> r.index >> ok >> n);
    if (good && eol + 1 + n > bytes.size() && keep_complete) break;
    if (!good || eol + 1 + n > bytes.size())
      throw IoError("sweep: malformed or truncated result in a worker's output");
    r.ok = ok == 1;
    r.text = bytes.substr(eol + 1, n);
    out.push_back(std::move(r));
    pos = eol + 1 + n;
  }
  return out;
}

/// The gathered sweep: header plus every successful case's rows in case order, and the failures.
class SweepReport {
 public:
  SweepReport() = default;

  /// Order `results` by case index; every case in [0, spec.cases) must appear exactly once.
  SweepReport(const SweepSpec& spec, std::vector<SweepResult> results) : columns_(spec.columns) {
    std::vector<const SweepResult*> by_index(spec.cases, nullptr);
    for (const auto& r : results) {
      if (r.index >= spec.cases || by_index[r.index] != nullptr)
        throw IoError("sweep: case " + std::to_string(r.index) + " reported twice or out of range");
      by_index[r.index] = &r;
    }
    for (std::size_t i = 0; i < spec.cases; ++i) {
      if (by_index[i] == nullptr) {
        errors_.push_back({i, "no result (its worker process died while running it or before)"});
      } else if (by_index[i]->ok) {
        rows_ += by_index[i]->text;
      } else {
        errors_.push_back({i, by_index[i]->text});
      }
    }
  }

  /// The CSV text: header line, then the rows of the successful cases in case order.
  std::string csv() const {
    std::string s;
    for (std::size_t i = 0; i < columns_.size(); ++i) s += (i ? "," : "") + columns_[i];
    return s + '\n' + rows_;
  }
  const std::vector<SweepError>& errors() const { return errors_; }
  /// 0 when every case succeeded, 1 otherwise.
  int exit_status() const { return errors_.empty() && !failed_elsewhere_ ? 0 : 1; }

  /// A report without rows that write() does not write: another sweep's, in a worker process.
  static SweepReport skipped(const SweepSpec& spec) {
    SweepReport r;
    r.columns_ = spec.columns;
    r.skipped_ = true;
    return r;
  }

  /// A report without rows whose exit status is 1: what an MPI rank other than 0 gets when a
  /// case failed (rank 0 holds and writes the failures).
  static SweepReport failed_elsewhere(const SweepSpec& spec) {
    SweepReport r;
    r.columns_ = spec.columns;
    r.failed_elsewhere_ = true;
    return r;
  }

  /// Write the CSV to `path` (creating folders); with failures also `<path>.errors.txt`, one line
  /// per failed case ("case I: message"), and the same lines on `log`. A skipped report (another
  /// sweep's, in a worker process) writes nothing.
  void write(const std::filesystem::path& path, std::ostream& log) const {
    if (skipped_) return;
    if (path.has_parent_path()) {
      std::error_code ec;
      std::filesystem::create_directories(path.parent_path(), ec);
      if (ec)
        throw IoError("sweep: cannot create folder '" + path.parent_path().string() + "': " + ec.message());
    }
    write_file(path, csv());
    std::filesystem::path err = path;
    err += ".errors.txt";
    if (errors_.empty()) {
      std::filesystem::remove(err);
      return;
    }
    std::string lines;
    for (const auto& e : errors_) lines += "case " + std::to_string(e.index) + ": " + e.message + '\n';
    write_file(err, lines);
    log << "sweep: " << errors_.size() << " of the cases failed (rows missing from '" << path.string()
        << "', listed in '" << err.string() << "'):\n"
        << lines;
  }

 private:
  static void write_file(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out) throw IoError("sweep: cannot write '" + p.string() + "'");
  }

  std::vector<std::string> columns_;
  std::string rows_;
  std::vector<SweepError> errors_;
  bool failed_elsewhere_ = false;
  bool skipped_ = false;
};

/// Run the cases `share` in this process.
inline std::vector<SweepResult> run_sweep_share(const SweepSpec& spec, const SweepFunction& fn,
                                                const std::vector<std::size_t>& share) {
  std::vector<SweepResult> out;
  out.reserve(share.size());
  for (const std::size_t i : share) out.push_back(run_sweep_case(spec, fn, i));
  return out;
}

/// How run_sweep() runs the cases.
struct SweepOptions {
  /// Worker processes (1: in this process, one after another). At most the number of cases.
  int processes = 1;
  /// This program's command line, run again by each worker process (needed when processes > 1).
  std::vector<std::string> argv;
};

namespace detail {

inline constexpr const char* sweep_worker_env = "PROPPANT_SWEEP_WORKER";

/// This process's role, read once from PROPPANT_SWEEP_WORKER=w/K/S:file: worker w of K for the
/// S-th run_sweep() call of the program (S counts from 0, so that `--all` runs of several sweeps
/// send each worker to the right one).
struct SweepWorkerRole {
  bool active = false;
  int worker = 0, workers = 0;
  std::size_t sweep = 0;
  std::string file;
};

inline const SweepWorkerRole& sweep_worker_role() {
  static const SweepWorkerRole role = [] {
    SweepWorkerRole r;
    const char* env = std::getenv(sweep_worker_env);
    if (env == nullptr) return r;
    const std::string what = env;
    const auto s1 = what.find('/');
    const auto s2 = s1 == std::string::npos ? s1 : what.find('/', s1 + 1);
    const auto colon = s2 == std::string::npos ? s2 : what.find(':', s2 + 1);
    if (colon == std::string::npos ||
        std::from_chars(what.data(), what.data() + s1, r.worker).ec != std::errc{} ||
        std::from_chars(what.data() + s1 + 1, what.data() + s2, r.workers).ec != std::errc{} ||
        std::from_chars(what.data() + s2 + 1, what.data() + colon, r.sweep).ec != std::errc{}) {
      std::fprintf(stderr, "sweep worker: malformed %s='%s' (expected w/K/S:file)\n", sweep_worker_env,
                   what.c_str());
      std::_Exit(3);
    }
    r.active = true;
    r.file = what.substr(colon + 1);
    return r;
  }();
  return role;
}

/// The number of this run_sweep() call in the program (0, 1, ...), the same in parent and workers.
inline std::size_t next_sweep_number() {
  static std::size_t n = 0;
  return n++;
}

/// In a worker process: run its share of this sweep, appending each result to the role's file
/// as it completes (a crash loses only the case that crashed and those after it), then exit.
[[noreturn]] inline void run_sweep_worker(const SweepSpec& spec, const SweepFunction& fn,
                                          const SweepWorkerRole& role) {
  ::unsetenv(sweep_worker_env);  // not inherited by what the cases run
  try {
    std::ofstream out(role.file, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("sweep worker: cannot open '" + role.file + "'");
    for (const std::size_t i : sweep_share(spec.cases, role.worker, role.workers)) {
      out << serialize_sweep_results({run_sweep_case(spec, fn, i)});
      out.flush();
      if (!out) throw IoError("sweep worker: cannot write '" + role.file + "'");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep worker %d/%d: %s\n", role.worker, role.workers, e.what());
    std::fflush(nullptr);
    std::_Exit(3);
  }
  std::fflush(nullptr);
  std::exit(0);
}

/// Spawn K copies of this executable as workers, wait for them, read their results. A worker that
/// dies leaves its cases without results (the report lists them as failed) and is named on stderr.
inline std::vector<SweepResult> run_sweep_processes(int k, std::size_t sweep,
                                                    const std::vector<std::string>& argv) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "proppant_sweep_XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr)
    throw IoError("run_sweep: cannot create a temporary folder from '" + tmpl + "'");
  const std::filesystem::path dir = tmpl;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> envs;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string_view(*e).rfind(std::string(sweep_worker_env) + "=", 0) != 0) envs.emplace_back(*e);
  }
  std::vector<pid_t> pids;
  for (int w = 0; w < k; ++w) {
    std::vector<std::string> env = envs;
    env.push_back(std::string(sweep_worker_env) + "=" + std::to_string(w) + "/" + std::to_string(k) + "/" +
                  std::to_string(sweep) + ":" + (dir / ("worker" + std::to_string(w) + ".bin")).string());
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    pid_t pid = 0;
    std::fflush(nullptr);
    const int rc = ::posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, args.data(), envp.data());
    if (rc != 0) {
      for (const pid_t p : pids) ::waitpid(p, nullptr, 0);
      std::filesystem::remove_all(dir);
      throw IoError("run_sweep: cannot start worker process " + std::to_string(w) + " of " +
                    std::to_string(k) + ": " + std::strerror(rc));
    }
    pids.push_back(pid);
  }
  std::vector<SweepResult> out;
  for (int w = 0; w < k; ++w) {
    int status = 0;
    ::waitpid(pids[static_cast<std::size_t>(w)], &status, 0);
    const auto file = dir / ("worker" + std::to_string(w) + ".bin");
    const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!clean) {
      std::fprintf(
          stderr, "run_sweep: worker process %d of %d %s; its unfinished cases have no result\n", w, k,
          WIFSIGNALED(status) ? ("died of signal " + std::to_string(WTERMSIG(status))).c_str()
                              : ("exited with status " + std::to_string(WEXITSTATUS(status))).c_str());
    }
    if (!std::filesystem::exists(file)) continue;
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (auto& r : deserialize_sweep_results(bytes, !clean)) out.push_back(std::move(r));
  }
  std::filesystem::remove_all(dir);
  return out;
}

}  // namespace detail

/// True in a worker process started by run_sweep(): code between sweeps that writes files or
/// plots should skip that work there (SweepReport::write already does nothing in a worker).
inline bool in_sweep_worker() { return detail::sweep_worker_role().active; }

/// Run the sweep serially or in worker processes (see the file comment) and gather it. In a
/// worker process this runs the worker's share of its own sweep and exits the process; the
/// program's other sweeps return an empty report there without running a case.
inline SweepReport run_sweep(const SweepSpec& spec, const SweepFunction& fn, const SweepOptions& opt = {}) {
  spec.validate();
  const std::size_t number = detail::next_sweep_number();
  const auto& role = detail::sweep_worker_role();
  if (role.active) {
    if (role.sweep == number) detail::run_sweep_worker(spec, fn, role);
    return SweepReport::skipped(spec);
  }
  if (opt.processes < 1)
    throw InvalidParameter("run_sweep: processes = " + std::to_string(opt.processes) +
                           "; valid: an integer >= 1");
  if (opt.processes == 1) return SweepReport(spec, run_sweep_share(spec, fn, sweep_share(spec.cases, 0, 1)));
  sweep_share(spec.cases, 0, opt.processes);  // checks processes <= cases
  if (opt.argv.empty())
    throw InvalidParameter("run_sweep: processes = " + std::to_string(opt.processes) +
                           " needs SweepOptions::argv (the command line each worker runs again)");
  return SweepReport(spec, detail::run_sweep_processes(opt.processes, number, opt.argv));
}

}  // namespace proppant::io
