#pragma once
/// \file
/// Umbrella header of the geometry layer: the `Geometry` concept and its models.
#include "proppant/geometry/box.hpp"
#include "proppant/geometry/branched_slot.hpp"
#include "proppant/geometry/geometry.hpp"
#include "proppant/geometry/settling_column.hpp"
#include "proppant/geometry/slot.hpp"
#include "proppant/geometry/uniform_flow.hpp"
