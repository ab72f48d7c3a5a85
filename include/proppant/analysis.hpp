#pragma once
/// \file
/// Post-processing of runs: pure functions of what the observers record (the counters' crossing
/// records, ...). ptc.hpp: the branched slot's particle transport coefficient (6.8).

#include "proppant/analysis/ptc.hpp"
