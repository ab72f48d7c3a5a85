#pragma once
/// \file
/// A progress line on stderr: simulated time, steps per second of wall time and the estimated
/// time left, "t 0.112/0.5 s  412 steps/s  ETA 0:15:42", rewritten in place (carriage return)
/// at most `refresh` seconds apart. Quiet when stderr is not a terminal (CI logs, pipes) unless
/// told otherwise; the line is ended by the destructor.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "proppant/core/error.hpp"

namespace proppant::solver {

/// Where the progress line goes.
enum class ProgressOutput {
  automatic,  ///< stderr, only when it is a terminal
  always,     ///< the given stream, always
  never       ///< nothing
};

class Progress {
 public:
  /// \param t_end the run's end time [s], > 0; \param refresh wall seconds between updates
  explicit Progress(double t_end, ProgressOutput mode = ProgressOutput::automatic,
                    std::ostream* out = &std::cerr, double refresh = 0.5)
      : state_(std::make_shared<State>()) {
    require_positive("Progress", "t_end", t_end);
    require_non_negative("Progress", "refresh", refresh);
    state_->t_end = t_end;
    state_->refresh = refresh;
    state_->out = out;
    state_->enabled =
        mode == ProgressOutput::always || (mode == ProgressOutput::automatic && ::isatty(2) == 1);
  }

  bool enabled() const { return state_->enabled; }

  template <class S>
  void operator()(const S& s, double t) {
    State& st = *state_;
    if (!st.enabled) return;
    const auto now = std::chrono::steady_clock::now();
    if (!st.started) {
      st.started = true;
      st.start = now;
      st.start_steps = s.steps();
      st.start_time = t;
    }
    const double wall = std::chrono::duration<double>(now - st.start).count();
    if (st.printed && wall - st.last_print < st.refresh && t < st.t_end) return;
    st.last_print = wall;
    st.printed = true;
    const double steps = static_cast<double>(s.steps() - st.start_steps);
    const double rate = wall > 0.0 ? steps / wall : 0.0;
    const double done = t - st.start_time;
    const double eta = done > 0.0 ? wall * (st.t_end - t) / done : 0.0;
    *st.out << '\r' << line(t, st.t_end, rate, eta) << std::flush;
  }

  /// The text of one progress line (also what tests check).
  static std::string line(double t, double t_end, double steps_per_second, double eta_seconds) {
    std::ostringstream os;
    os.precision(3);
    os << "t " << t << "/" << t_end << " s  " << std::llround(steps_per_second) << " steps/s  ETA ";
    const long long e = std::llround(std::max(0.0, eta_seconds));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", e / 3600, (e / 60) % 60, e % 60);
    os << buf;
    return os.str();
  }

 private:
  struct State {
    double t_end = 1.0, refresh = 0.5;
    std::ostream* out = nullptr;
    bool enabled = false, started = false, printed = false;
    std::chrono::steady_clock::time_point start{};
    long start_steps = 0;
    double start_time = 0.0, last_print = 0.0;
    ~State() {
      if (enabled && printed && out) *out << '\n' << std::flush;
    }
  };
  std::shared_ptr<State> state_;  // copies (the observer tuple) share one line
};

}  // namespace proppant::solver
