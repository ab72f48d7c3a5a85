// Mistake: a material where the contact law goes. Expected: "argument 2 must be a ContactLaw".
#include "proppant/solver.hpp"

int main() {
  using Solver =
      proppant::ResolvedSolver<proppant::rheology::Newtonian, proppant::dem::Material,
                               proppant::coupling::FictitiousDomain<proppant::coupling::WithRotation>,
                               proppant::geometry::Box>;
  return sizeof(Solver) > 0 ? 0 : 1;
}
