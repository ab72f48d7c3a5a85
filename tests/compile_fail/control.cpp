// Positive control of the compile-fail machinery: a correct composition builds.
#include "proppant/solver.hpp"

int main() {
  using Solver =
      proppant::ResolvedSolver<proppant::rheology::Newtonian, proppant::dem::HertzMindlin,
                               proppant::coupling::FictitiousDomain<proppant::coupling::WithRotation>,
                               proppant::geometry::Box>;
  return sizeof(Solver) > 0 ? 0 : 1;
}
