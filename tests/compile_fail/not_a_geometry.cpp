// Mistake: the grid where the geometry goes. Expected: "argument 4 must be a Geometry".
#include "proppant/solver.hpp"

int main() {
  using Solver =
      proppant::ResolvedSolver<proppant::rheology::Newtonian, proppant::dem::HertzMindlin,
                               proppant::coupling::FictitiousDomain<proppant::coupling::WithRotation>,
                               proppant::cfd::MacGrid>;
  return sizeof(Solver) > 0 ? 0 : 1;
}
