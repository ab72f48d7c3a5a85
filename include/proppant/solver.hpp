#pragma once
/// \file
/// Umbrella header of the solver layer: ResolvedSolver, its approved combinations and observers.
#include "proppant/solver/checkpoint.hpp"
#include "proppant/solver/combinations.hpp"
#include "proppant/solver/csv_series.hpp"
#include "proppant/solver/observer.hpp"
#include "proppant/solver/progress.hpp"
#include "proppant/solver/pvd_series.hpp"
#include "proppant/solver/resolved_solver.hpp"
