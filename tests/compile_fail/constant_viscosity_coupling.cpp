// Mistake: a coupling whose force integral is (2.17)'s nu lap u, with a shear-thinning fluid.
// Expected: "this coupling's force integral assumes a constant viscosity".
#include <string_view>

#include "proppant/rheology.hpp"
#include "proppant/solver.hpp"

struct LiteralLaplacianCoupling {
  struct Params {};
  static constexpr std::string_view name() { return "LiteralLaplacianCoupling"; }
  static constexpr bool needs_constant_viscosity = true;
  template <class Flow>
  void fluid_step(Flow&, proppant::dem::ParticleSet&, double) {}
  void save(proppant::io::BinaryOut&) const {}
  void load(proppant::io::BinaryIn&) {}
};

int main() {
  static_assert(proppant::coupling::CouplingScheme<LiteralLaplacianCoupling>);
  using Solver = proppant::ResolvedSolver<proppant::rheology::PowerLaw, proppant::dem::HertzMindlin,
                                          LiteralLaplacianCoupling, proppant::geometry::Box>;
  return sizeof(Solver) > 0 ? 0 : 1;
}
