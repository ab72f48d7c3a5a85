#pragma once
/// \file
/// Layer umbrella: the planar 3D hydraulic fracture simulator of chapter 5 (eq. 5.3-5.10): the
/// fracture-plane mesh, elasticity (5.3) on the coplanar FFT operator, the level set and front
/// reconstruction, tip asymptotes (ILSA), power-law lubrication with Carter leak-off, the EHL
/// solve, re-meshing, the time-stepping simulator and the reference solutions.

#include "proppant/fracture/benchmarks.hpp"
#include "proppant/fracture/ehl.hpp"
#include "proppant/fracture/elasticity.hpp"
#include "proppant/fracture/front.hpp"
#include "proppant/fracture/initial_state.hpp"
#include "proppant/fracture/leak_off.hpp"
#include "proppant/fracture/level_set.hpp"
#include "proppant/fracture/lubrication.hpp"
#include "proppant/fracture/mesh.hpp"
#include "proppant/fracture/propagation.hpp"
#include "proppant/fracture/properties.hpp"
#include "proppant/fracture/proppant/pack.hpp"
#include "proppant/fracture/proppant/pumping_schedule.hpp"
#include "proppant/fracture/proppant/transport_models.hpp"
#include "proppant/fracture/proppant_coupling.hpp"
#include "proppant/fracture/reference/pkn.hpp"
#include "proppant/fracture/reference/radial.hpp"
#include "proppant/fracture/remesh.hpp"
#include "proppant/fracture/simulator.hpp"
#include "proppant/fracture/state.hpp"
#include "proppant/fracture/step_controls.hpp"
#include "proppant/fracture/tip_asymptote.hpp"
#include "proppant/fracture/volume_control.hpp"
