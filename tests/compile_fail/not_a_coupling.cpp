// Mistake: the rotation tag alone where the coupling scheme goes. Expected: "argument 3 must be a
// CouplingScheme".
#include "proppant/solver.hpp"

int main() {
  using Solver = proppant::ResolvedSolver<proppant::rheology::Newtonian, proppant::dem::HertzMindlin,
                                          proppant::coupling::WithRotation, proppant::geometry::Box>;
  return sizeof(Solver) > 0 ? 0 : 1;
}
