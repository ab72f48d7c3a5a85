#pragma once
/// \file
/// Umbrella header of the coupling layer: solid fraction of spheres on the MAC grid,
/// regularised delta kernels and Lagrangian markers, sub-grid lubrication, the coupling interval.
#include "proppant/coupling/coupling_interval.hpp"
#include "proppant/coupling/coupling_scheme.hpp"
#include "proppant/coupling/delta_kernel.hpp"
#include "proppant/coupling/direct_forcing.hpp"
#include "proppant/coupling/fictitious_domain.hpp"
#include "proppant/coupling/lagrangian_markers.hpp"
#include "proppant/coupling/lubrication.hpp"
#include "proppant/coupling/rotation.hpp"
#include "proppant/coupling/solid_fraction.hpp"
