#pragma once
/// \file
/// Approved compositions of ResolvedSolver, named after the studies that use them, and the
/// list the tests run over (TEMPLATE_LIST_TEST_CASE).

#include <tuple>

#include "proppant/coupling/direct_forcing.hpp"
#include "proppant/coupling/fictitious_domain.hpp"
#include "proppant/dem/contact/hertz_mindlin.hpp"
#include "proppant/geometry/box.hpp"
#include "proppant/rheology/newtonian.hpp"
#include "proppant/solver/resolved_solver.hpp"

namespace proppant::solver {

/// ten Cate et al. (2002, Phys. Fluids 14:4012) settling sphere in a closed box, with the
/// dissertation's scheme (seed 2.5) and rotation imposed as CFDEM does.
using TenCateSettlingSphere =
    ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::FictitiousDomain<coupling::WithRotation>,
                   geometry::Box>;

/// The dissertation's own scheme, without rotation in the imposition (seed 2.18).
using SeedSettlingSphere =
    ResolvedSolver<rheology::Newtonian, dem::HertzMindlin,
                   coupling::FictitiousDomain<coupling::WithoutRotation>, geometry::Box>;

/// The accurate alternative: regularised-delta direct forcing (Uhlmann 2005; Breugem 2012;
/// Kempe & Froehlich 2012), dt-independent steady drag (tests/coupling/sphere_array.test.cpp).
using DirectForcingSettlingSphere =
    ResolvedSolver<rheology::Newtonian, dem::HertzMindlin, coupling::DirectForcing<>, geometry::Box>;

/// The combinations the tests run over.
using TestedCombinations = std::tuple<TenCateSettlingSphere, SeedSettlingSphere, DirectForcingSettlingSphere>;

}  // namespace proppant::solver
