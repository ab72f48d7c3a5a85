// Mistake: a rheology where the turbulence closure goes. Expected: "argument 5 must be a
// TurbulenceModel".
#include "proppant/solver.hpp"

int main() {
  using Solver = proppant::ResolvedSolver<proppant::rheology::Newtonian, proppant::dem::HertzMindlin,
                                          proppant::coupling::DirectForcing<>, proppant::geometry::Box,
                                          proppant::rheology::Newtonian>;
  return sizeof(Solver) > 0 ? 0 : 1;
}
