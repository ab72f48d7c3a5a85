#pragma once
/// \file
/// Umbrella header of the geometry layer: the `Geometry` concept and the `Box` model.
#include "proppant/geometry/box.hpp"
#include "proppant/geometry/branched_slot.hpp"
#include "proppant/geometry/geometry.hpp"
