#pragma once
/// \file
/// The `Geometry` role of the resolved solver: a policy that describes, and only describes, the
/// flow box and what lives in it: the grid, the face conditions, the solid mask (static
/// immersed walls), the DEM domain and walls, insertion regions and counters. The solver
/// builds its engines from these; the geometry holds no state that changes during a run, so a
/// checkpoint rebuilds it from its Params.

#include <concepts>
#include <string_view>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/periodic_drive.hpp"
#include "proppant/cfd/solid_mask.hpp"
#include "proppant/dem/domain.hpp"
#include "proppant/dem/insertion_region.hpp"
#include "proppant/dem/plane_counter.hpp"
#include "proppant/dem/seeding.hpp"
#include "proppant/dem/simulation.hpp"

namespace proppant::geometry {

template <class G>
concept Geometry = requires(const G& g) {
  // A printable name for logs and checkpoint headers.
  { G::name() } -> std::convertible_to<std::string_view>;
  // Runtime parameters as one documented aggregate.
  typename G::Params;
  { g.params() } -> std::convertible_to<const typename G::Params&>;
  // The fluid grid and its six face conditions.
  { g.grid() } -> std::convertible_to<cfd::MacGrid>;
  { g.boundary() } -> std::convertible_to<cfd::BoxBoundary>;
  // Static solids inside the box (empty mask: none).
  { g.solid_mask() } -> std::convertible_to<cfd::SolidMask>;
  // The DEM side: domain (periodic axes match the flow's), walls, insertion regions, counters.
  { g.dem_domain() } -> std::convertible_to<dem::Domain>;
  { g.walls() } -> std::convertible_to<std::vector<dem::Wall>>;
  { g.insertion_regions() } -> std::convertible_to<std::vector<dem::InsertionParams>>;
  { g.counters() } -> std::convertible_to<std::vector<dem::PlaneCounter>>;
};

/// Optional: a geometry that drives its flow (a periodic slot's flow-rate control); the
/// resolved solver installs drive() at construction.
template <class G>
concept DrivenGeometry = Geometry<G> && requires(const G& g) {
  { g.drive() } -> std::convertible_to<cfd::PeriodicDrive>;
};

/// Optional: a geometry with an initial random seeding region (6.2.3: dem::seed_random).
template <class G>
concept SeededGeometry = Geometry<G> && requires(const G& g) {
  { g.seeding() } -> std::convertible_to<dem::SeedingParams>;
};

}  // namespace proppant::geometry
