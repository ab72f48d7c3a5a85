#pragma once
/// \file
/// Umbrella header of the cfd layer: MAC grid, box-face conditions, inflow profiles, solid
/// mask, FFT pressure solver, periodic drives, turbulence slot and the incompressible engine.
#include "proppant/cfd/advection.hpp"
#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/fft_poisson.hpp"
#include "proppant/cfd/flow_forces.hpp"
#include "proppant/cfd/flow_vtk.hpp"
#include "proppant/cfd/incompressible_flow.hpp"
#include "proppant/cfd/inflow_profiles.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/periodic_drive.hpp"
#include "proppant/cfd/prescribed_velocity.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/cfd/turbulence.hpp"
#include "proppant/cfd/turbulence/channel.hpp"
#include "proppant/cfd/turbulence/k_epsilon.hpp"
#include "proppant/cfd/turbulence/launder_sharma.hpp"
#include "proppant/cfd/viscosity_factor.hpp"
