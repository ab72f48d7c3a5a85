// Mistake: the rheology and the contact law swapped. Expected: "argument 1 must be a Rheology".
#include "proppant/solver.hpp"

int main() {
  using Solver =
      proppant::ResolvedSolver<proppant::dem::HertzMindlin, proppant::rheology::Newtonian,
                               proppant::coupling::FictitiousDomain<proppant::coupling::WithRotation>,
                               proppant::geometry::Box>;
  return sizeof(Solver) > 0 ? 0 : 1;
}
