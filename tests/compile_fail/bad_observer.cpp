// Mistake: an observer that takes the time only. Expected: "an observer must be callable as obs(const
// solver&, double t)".
#include <tuple>

#include "proppant/solver.hpp"

int main() {
  using Solver = proppant::solver::TenCateSettlingSphere;
  Solver::Params p;
  p.flow.max_time_step = 1e-3;
  Solver s(proppant::geometry::Box{}, proppant::rheology::Newtonian({1e-3}), {proppant::dem::Material{}}, p);
  auto obs = std::tuple{[](double) {}};
  s.run(1e-3, obs);
  return 0;
}
