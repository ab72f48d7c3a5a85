#pragma once
/// \file
/// Observers of the resolved solver, after Boost.Odeint: an observer is anything callable as
/// obs(const Solver&, double t); the solver calls each one on the initial state and after every
/// step. They read, never write. Scheduling wrappers decide from the solver's clock alone
/// (time(), last_time_step(), steps()) and keep no counter, so a resumed run needs nothing
/// from them:
///   every(interval, obs)     calls obs on the initial state and on the first step at or after
///                            each multiple of `interval` [s] (the multiple k interval was
///                            crossed during the last step: floor(t/interval) changed);
///   every_steps(k, obs)      calls obs when steps() is a multiple of k (step 0 included);
///   ObserverList<Solver>     a run-time list of std::function observers, itself one observer.

#include <cmath>
#include <concepts>
#include <functional>
#include <utility>
#include <vector>

#include "proppant/core/error.hpp"

namespace proppant::solver {

template <class O, class S>
concept Observer = std::invocable<O&, const S&, double>;

/// Calls the wrapped observer once per `interval` of simulated time.
template <class O>
class Every {
 public:
  Every(double interval, O obs) : interval_(interval), obs_(std::move(obs)) {
    require_positive("every", "interval", interval);
  }
  template <class S>
  void operator()(const S& s, double t) {
    if (s.steps() == 0 || crossed(t, s.last_time_step())) obs_(s, t);
  }
  O& observer() { return obs_; }
  const O& observer() const { return obs_; }

 private:
  bool crossed(double t, double dt) const {
    // Relative slack so that t = k interval computed as a sum of steps still counts as k.
    const double eps = 1e-9;
    return std::floor(t / interval_ + eps) > std::floor((t - dt) / interval_ + eps);
  }
  double interval_;
  O obs_;
};

/// Calls the wrapped observer when the step count is a multiple of k.
template <class O>
class EverySteps {
 public:
  EverySteps(long k, O obs) : k_(k), obs_(std::move(obs)) {
    if (k < 1) throw_invalid("every_steps", "k", static_cast<double>(k), "[1, inf)");
  }
  template <class S>
  void operator()(const S& s, double t) {
    if (s.steps() % k_ == 0) obs_(s, t);
  }
  O& observer() { return obs_; }

 private:
  long k_;
  O obs_;
};

template <class O>
Every<O> every(double interval, O obs) {
  return Every<O>(interval, std::move(obs));
}
template <class O>
EverySteps<O> every_steps(long k, O obs) {
  return EverySteps<O>(k, std::move(obs));
}

/// Observers chosen at run time (Odeint's observer_collection).
template <class S>
class ObserverList {
 public:
  using Function = std::function<void(const S&, double)>;
  ObserverList& add(Function f) {
    list_.push_back(std::move(f));
    return *this;
  }
  void operator()(const S& s, double t) {
    for (auto& f : list_) f(s, t);
  }
  std::size_t size() const { return list_.size(); }

 private:
  std::vector<Function> list_;
};

}  // namespace proppant::solver
