#pragma once
/// \file
/// The standard k-epsilon closure (Jones & Launder 1972, constants of Launder & Spalding 1974)
/// with log-law wall functions, as a transported TurbulenceModel of the flow engine: the model
/// the dissertation used for its turbulent cases (Re_p 4000 in 3.4, Re_s 4000 and 8000 in 6.3.5).
///
/// Model (incompressible, rho constant):
///     dk/dt   + u . grad k   = div((nu + nu_t / sigma_k)   grad k)   + G - eps
///     deps/dt + u . grad eps = div((nu + nu_t / sigma_eps) grad eps) + (eps / k)(C1 G - C2 eps)
///     nu_t = C_mu k^2 / eps,   G = nu_t gamma^2 = 2 nu_t S:S,   eta_t = rho nu_t
/// with C_mu 0.09, C1 1.44, C2 1.92, sigma_k 1.0, sigma_eps 1.3; nu = eta_fluid / rho is the
/// molecular viscosity of the fluid policy at the local shear rate (a power-law fluid gets its
/// apparent viscosity: see docs/cfd.md for what that does and does not cover).
///
/// Discretisation. k and eps at cell centres; transport by the bounded scheme of
/// scalar_transport.hpp (first-order upwind with the MAC face velocities, central diffusion,
/// explicit, sub-cycled so that every step is a convex combination: dt_sub * rate <= 1/1.05);
/// sources linearised after Patankar (1980): the production explicit (>= 0), the destruction
/// implicit with the old time scale k/eps,
///     k'   = (k*   + dt G) / (1 + dt eps/k),
///     eps' = (eps* + dt C1 (eps/k) G) / (1 + dt C2 eps/k),
/// so k and eps stay > 0 for any dt. G uses eta_t of the step's start (the engine's order,
/// turbulence.hpp). Cells next to a wall (a box wall or a solid cell) take the wall function's
/// production and their eps is set, not solved (wall_functions.hpp); the wall shear reaches the
/// momentum equation through eta_t on the edges that lie on the wall (the wall viscosity
/// nu_t,w). Elsewhere an edge takes the mean eta_t of its fluid cells.
///
/// Boundaries of k and eps: periodic faces wrap; walls and solids: no flux; Outflow,
/// ConstantPressure and VelocityOutlet: zero gradient; Inflow faces: a prescribed value, Params::inflow(x) if
/// set, else from a turbulence intensity I and length scale l on the face:
///     k_in = 3/2 (I <|u_n|>)^2,   eps_in = C_mu^(3/4) k_in^(3/2) / l
/// (<|u_n|> the face-mean inflow speed; l defaults to 0.14 times the face's extent across its
/// walls, 0.07 hydraulic diameters of a slot; where no wall crosses the face, the smaller extent).
///
/// Validity: fully turbulent flow away from walls; wall-adjacent cells in the log layer
/// (30 < y+ < 300 for the standard wall function). Masked walls: the staircase faces of the
/// solid cells, at half a cell; moving immersed solids get no wall function. Units: SI.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/detail/flow_checkpoint.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/turbulence.hpp"
#include "proppant/cfd/turbulence/detail/edge_viscosity.hpp"
#include "proppant/cfd/turbulence/detail/inflow.hpp"
#include "proppant/cfd/turbulence/detail/two_equation_state.hpp"
#include "proppant/cfd/turbulence/scalar_transport.hpp"
#include "proppant/cfd/turbulence/wall_functions.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::cfd {

/// The standard k-epsilon closure with log-law wall functions (see the file comment).
class KEpsilon : public detail::TwoEquationState<KEpsilon> {
 public:
  struct Params {
    double c_mu = 0.09;                 ///< C_mu [-], > 0 (Launder & Spalding 1974)
    double c1 = 1.44;                   ///< C_eps1 [-], > 0
    double c2 = 1.92;                   ///< C_eps2 [-], > 0
    double sigma_k = 1.0;               ///< turbulent Prandtl number of k [-], > 0
    double sigma_epsilon = 1.3;         ///< turbulent Prandtl number of epsilon [-], > 0
    double von_karman_constant = 0.41;  ///< kappa of the wall function [-], > 0 (as (6.2))
    double log_law_intercept = 5.2;     ///< B of the wall function [-], > 0 (as (6.3))
    WallFunctionKind wall_function = WallFunctionKind::standard;  ///< log-law variant
    double initial_k = 1e-4;                                      ///< uniform initial k [m^2/s^2], > 0
    double initial_dissipation = 1e-4;                            ///< uniform initial epsilon [m^2/s^3], > 0
    double inflow_intensity = 0.05;                               ///< I on Inflow faces [-], in (0, 1]
    double inflow_length_scale = 0.0;  ///< l on Inflow faces [m], >= 0 (0: the default above)
    /// k and epsilon on Inflow faces at face point x [m] (overrides intensity and length scale).
    std::function<KEpsilonValue(const Vec3& x)> inflow;
    int max_substeps = 10000;  ///< cap on the transport sub-steps of one flow step, >= 1
  };

  static constexpr bool adds_viscosity = true;
  static constexpr bool transported = true;
  static constexpr std::string_view name() { return "KEpsilon"; }
  static constexpr const char* dissipation_label = "epsilon";
  static constexpr const char* constants_label = "(C_mu, C1, C2, sigmas, wall function)";

  KEpsilon() : KEpsilon(Params{}) {}
  explicit KEpsilon(Params p)
      : params_(validated(std::move(p))),
        wall_(params_.c_mu, params_.von_karman_constant, params_.log_law_intercept, params_.wall_function) {}

  const Params& params() const { return params_; }
  const LogLawWallFunction& wall_function() const { return wall_; }
  /// Every constant that changes the solution, named (configuration_digest() and the coupled
  /// checkpoint's mismatch message use them; Params::inflow, a function, is not among them).
  std::vector<std::pair<std::string, double>> constants() const {
    const auto& p = params_;
    return {
        {"c_mu", p.c_mu},
        {"c1", p.c1},
        {"c2", p.c2},
        {"sigma_k", p.sigma_k},
        {"sigma_epsilon", p.sigma_epsilon},
        {"von_karman_constant", p.von_karman_constant},
        {"log_law_intercept", p.log_law_intercept},
        {"wall_function (0 standard, 1 scalable)", static_cast<double>(static_cast<int>(p.wall_function))},
        {"inflow_intensity", p.inflow_intensity},
        {"inflow_length_scale", p.inflow_length_scale},
        {"max_substeps", static_cast<double>(p.max_substeps)}};
  }

  /// Allocate the fields on the engine's grid, uniform at the initial values.
  void attach(const MacGrid& grid) {
    attach_fields(grid, params_.initial_k, params_.initial_dissipation);
    for (Field3<double>* f :
         {&k_new_, &eps_new_, &production_, &wall_production_, &wall_dissipation_, &dk_, &de_, &mol_})
      *f = grid.make_field();
    for (auto& w : mut_wall_) w = grid.make_field();
  }

  // ---- the engine's hooks (turbulence.hpp) ---------------------------------------------------
  /// eta_t at cells, wall faces and edges from the current k, eps and flow state.
  void eddy_viscosity(const TurbulenceFlowState& s) {
    require_attached("eddy_viscosity");
    const FaceLayout& L = s.layout;
    faces_ = CellFaces(L, s.ghosts.boundary());
    collect_wall_faces(s);
    const double rho = s.density;
    L.for_cells([&](Index, Index, Index, Index q) {
      mut_cell_[q] = L.is_solid(q) ? 0.0 : rho * params_.c_mu * k_[q] * k_[q] / eps_[q];
    });
    // Wall faces: the wall viscosity per axis (mean over the two sides when both are walls),
    // the production and dissipation of the cell (mean over its wall faces).
    for (int a = 0; a < 3; ++a) mut_wall_[a].fill(0.0);
    wall_production_.fill(0.0);
    wall_dissipation_.fill(0.0);
    for (auto& w : walls_) {
      const WallFunctionValues v = wall_.evaluate(k_[w.q], w.distance, w.nu, w.speed);
      w.y_star = v.y_star;
      w.shear_stress = v.shear_stress;
      mut_wall_[w.axis][w.q] += rho * v.wall_viscosity / w.per_axis;
      wall_production_[w.q] += v.production / w.per_cell;
      wall_dissipation_[w.q] += v.dissipation / w.per_cell;
    }
    detail::edge_eddy_viscosity(L, s.ghosts.boundary(), mut_cell_, mut_wall_, mut_edge_);
  }

  /// Advance k and eps by dt [s] (turbulence.hpp: after the step's viscosity is fixed).
  void advance(const TurbulenceFlowState& s, double dt) {
    require_attached("advance");
    require_positive("KEpsilon::advance", "dt", dt);
    const FaceLayout& L = s.layout;
    const double rho = s.density;
    // Production, diffusivities (fixed over the step).
    L.for_cells([&](Index, Index, Index, Index q) {
      if (L.is_solid(q)) return;
      const double nu = s.molecular_viscosity[q] / rho, nut = mut_cell_[q] / rho;
      mol_[q] = nu;
      production_[q] =
          faces_.near_wall(q) ? wall_production_[q] : nut * std::max(s.shear_rate_squared[q], 0.0);
      dk_[q] = nu + nut / params_.sigma_k;
      de_[q] = nu + nut / params_.sigma_epsilon;
    });
    collect_inflow(s);
    const int nsub = substeps(s, dt, dk_, de_, WallScalar::zero_flux);
    const double ds = dt / nsub;
    const double c1 = params_.c1, c2 = params_.c2;
    for (int sub = 0; sub < nsub; ++sub) {
      fill_ghosts(s);
      L.for_cells([&](Index, Index, Index, Index q) {
        if (L.is_solid(q)) {
          k_new_[q] = k_[q];
          eps_new_[q] = eps_[q];
          return;
        }
        const double kt = scalar_transport::step(L, faces_, s.velocity, k_, dk_, ds, q);
        const double et = scalar_transport::step(L, faces_, s.velocity, eps_, de_, ds, q);
        const double rate = eps_[q] / k_[q];  // 1 / time scale, from the old values
        const double g = production_[q];
        k_new_[q] = (kt + ds * g) / (1.0 + ds * rate);
        eps_new_[q] = (et + ds * c1 * rate * g) / (1.0 + ds * c2 * rate);
      });
      std::swap(k_, k_new_);
      std::swap(eps_, eps_new_);
      set_wall_dissipation();
    }
    ++steps_;
    check(L);
    L.for_cells([&](Index, Index, Index, Index q) {
      mut_cell_[q] = L.is_solid(q) ? 0.0 : rho * params_.c_mu * k_[q] * k_[q] / eps_[q];
    });
    last_substeps_ = nsub;
  }

  /// One wall face of a near-wall cell, as of the last eddy_viscosity call.
  struct WallFace {
    Index q = 0;                ///< cell (linear index)
    int axis = 0;               ///< wall-normal axis
    int side = 0;               ///< 0: wall on the low side of the cell, 1: high side
    double distance = 0.0;      ///< y_P [m]
    double nu = 0.0;            ///< molecular kinematic viscosity [m^2/s]
    double speed = 0.0;         ///< |U_P - U_wall| tangential [m/s]
    double y_star = 0.0;        ///< y* [-]
    double shear_stress = 0.0;  ///< tau_w / rho [m^2/s^2]
    double per_axis = 1.0;      ///< wall faces of the cell along this axis (1 or 2)
    double per_cell = 1.0;      ///< wall faces of the cell
  };
  const std::vector<WallFace>& wall_faces() const { return walls_; }

 private:
  static Params validated(Params p) {
    require_positive(name(), "c_mu", p.c_mu);
    require_positive(name(), "c1", p.c1);
    require_positive(name(), "c2", p.c2);
    require_positive(name(), "sigma_k", p.sigma_k);
    require_positive(name(), "sigma_epsilon", p.sigma_epsilon);
    require_positive(name(), "von_karman_constant", p.von_karman_constant);
    require_positive(name(), "log_law_intercept", p.log_law_intercept);
    require_positive(name(), "initial_k", p.initial_k);
    require_positive(name(), "initial_dissipation", p.initial_dissipation);
    require_in_range(name(), "inflow_intensity", p.inflow_intensity, 0.0, 1.0, Bound::open, Bound::closed);
    require_non_negative(name(), "inflow_length_scale", p.inflow_length_scale);
    if (p.max_substeps < 1) throw_invalid(name(), "max_substeps", p.max_substeps, "[1, inf)");
    return p;
  }

  // Near-wall faces with their distance, viscosity and tangential speed.
  void collect_wall_faces(const TurbulenceFlowState& s) {
    const FaceLayout& L = s.layout;
    const BoxBoundary& bc = s.ghosts.boundary();
    const double rho = s.density;
    walls_.clear();
    L.for_cells([&](Index i, Index j, Index k, Index q) {
      if (L.is_solid(q)) return;
      const std::array<Index, 3> idx{i, j, k};
      std::size_t first = walls_.size();
      for (int a = 0; a < 3; ++a) {
        int count = 0;
        for (int side = 0; side < 2; ++side) {
          if (faces_.kind(q, a, side) != CellFaceKind::wall) continue;
          ++count;
          Vec3 wall_velocity = Vec3::Zero();
          const bool box_face = !L.periodic(a) && idx[a] == (side == 0 ? 0 : L.n(a) - 1);
          if (box_face)
            if (const auto* m = std::get_if<MovingWall>(&bc.at(a, side))) wall_velocity = m->velocity;
          double u2 = 0.0;
          for (int c = 0; c < 3; ++c) {
            if (c == a) continue;
            const double uc = 0.5 * (s.velocity[c][q] + s.velocity[c][q + L.offset(c)]) - wall_velocity[c];
            u2 += uc * uc;
          }
          WallFace w;
          w.q = q;
          w.axis = a;
          w.side = side;
          w.distance = 0.5 * L.h(a);
          w.nu = s.molecular_viscosity[q] / rho;
          w.speed = std::sqrt(u2);
          walls_.push_back(w);
        }
        for (std::size_t m = walls_.size() - static_cast<std::size_t>(count); m < walls_.size(); ++m)
          walls_[m].per_axis = count;
      }
      for (std::size_t m = first; m < walls_.size(); ++m)
        walls_[m].per_cell = static_cast<double>(walls_.size() - first);
    });
  }

  // eps of the near-wall cells from the current k (the wall function's value).
  void set_wall_dissipation() {
    wall_dissipation_.fill(0.0);
    for (const auto& w : walls_)
      wall_dissipation_[w.q] += wall_.evaluate(k_[w.q], w.distance, w.nu, w.speed).dissipation / w.per_cell;
    for (const auto& w : walls_) eps_[w.q] = wall_dissipation_[w.q];
  }

  friend class detail::TwoEquationState<KEpsilon>;
  Params params_;
  LogLawWallFunction wall_;
  Field3<double> k_new_, eps_new_, production_, wall_production_, wall_dissipation_;
  Field3<double> dk_, de_, mol_;
  std::array<Field3<double>, 3> mut_wall_;
  std::vector<WallFace> walls_;
};

}  // namespace proppant::cfd
