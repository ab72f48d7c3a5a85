#pragma once
/// \file
/// Everything in proppant. Each layer also has its own umbrella header (proppant/<layer>.hpp).
#include "proppant/analysis.hpp"
#include "proppant/cfd.hpp"
#include "proppant/core.hpp"
#include "proppant/correlations.hpp"
#include "proppant/coupling.hpp"
#include "proppant/ddm.hpp"
#include "proppant/dem.hpp"
#include "proppant/fracture.hpp"
#include "proppant/geometry.hpp"
#include "proppant/io.hpp"
#include "proppant/rheology.hpp"
#include "proppant/solver.hpp"
#include "proppant/version.hpp"
