#pragma once
/// \file
/// Umbrella header of the dem layer: particle set, materials, contact laws, walls, periodic
/// domain, neighbour lists, stable time step, seeding, insertion, counters and the engine.
#include "proppant/dem/contact/contact_law.hpp"
#include "proppant/dem/contact/hertz_mindlin.hpp"
#include "proppant/dem/contact/linear_spring_dashpot.hpp"
#include "proppant/dem/contact/mindlin_deresiewicz.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/insertion_region.hpp"
#include "proppant/dem/jammed.hpp"
#include "proppant/dem/mass_rate.hpp"
#include "proppant/dem/material.hpp"
#include "proppant/dem/neighbour_list.hpp"
#include "proppant/dem/particle_set.hpp"
#include "proppant/dem/plane_counter.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/dem/simulation.hpp"
#include "proppant/dem/time_step.hpp"
#include "proppant/dem/wall.hpp"
