#pragma once
/// \file
/// The low-Reynolds-number k-epsilon closure of Launder & Sharma (1974), integrated to the wall
/// (first cell at y+ ~ 1-3, no wall function): the second transported TurbulenceModel of the
/// flow engine, for the dissertation's branched-slot cases at Re_tau 70-130 (6.3.5), where the
/// first cell of a 4-cells-per-diameter grid sits at y+ 2-3 and wall functions do not apply.
///
/// Model (B. E. Launder, B. I. Sharma, "Application of the energy-dissipation model of turbulence
/// to the calculation of flow near a spinning disc", Lett. Heat Mass Transfer 1 (1974) 131-138;
/// the form of Patel, Rodi & Scheuerer, AIAA J. 23 (1985) 1308-1319, table 1, and of
/// OpenFOAM's LaunderSharmaKE), with eps~ = eps - D the "isotropic" dissipation:
///     dk/dt   + u . grad k   = div((nu + nu_t/sigma_k)   grad k)   + G - eps~ - D
///     deps~/dt + u . grad eps~ = div((nu + nu_t/sigma_eps) grad eps~)
///                                + C1 G eps~/k - C2 f2 eps~^2/k + E
///     nu_t = C_mu f_mu k^2 / eps~,   G = nu_t gamma^2,   Rt = k^2 / (nu eps~)
///     f_mu = exp(-3.4 / (1 + Rt/50)^2),   f2 = 1 - 0.3 exp(-Rt^2)
///     D = 2 nu |grad sqrt(k)|^2,   E = 2 nu nu_t (d^2 U_i / dx_j dx_k)^2
/// constants C_mu 0.09, C1 1.44, C2 1.92, sigma_k 1.0, sigma_eps 1.3. Walls: k = 0 and eps~ = 0
/// on the wall face (box walls and solid cells alike), nu_t = 0 on wall edges.
///
/// Discretisation: the transport of k_epsilon.hpp (bounded upwind advection, central diffusion,
/// explicit sub-cycling) with the wall values imposed half a cell from the centre
/// (WallScalar::zero_value); Patankar sinks, so k, eps~ > 0 for any dt:
///     k'    = (k*    + dt G) / (1 + dt (eps~ + D) / k)
///     eps~' = (eps~* + dt (C1 (eps~/k) G + E)) / (1 + dt C2 f2 eps~/k)
/// D and E at cell centres from the quadratic through the cell, its neighbours and the wall
/// values (U = U_wall, sqrt(k) = 0 at half a cell; exact for quadratic profiles); open and
/// inflow faces zero gradient for U. E keeps only the unmixed second derivatives d^2 U_i / dx_j^2
/// (exact for a channel or a slot; the mixed ones of 3D corners are left out). D is evaluated
/// every sub-step, E once per flow step (it depends on U and nu_t only).
///
/// Validity: wall-resolved grids (first cell centre at y+ <= ~3); any Reynolds number the
/// model's damping covers (the verification: channel Re_tau 180 and 395, docs/turbulence.md).
/// Units: SI.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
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
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::cfd {

/// The Launder-Sharma low-Re k-epsilon closure (see the file comment). dissipation() is eps~.
class LaunderSharmaKEpsilon : public detail::TwoEquationState<LaunderSharmaKEpsilon> {
 public:
  struct Params {
    double c_mu = 0.09;                 ///< C_mu [-], > 0 (Launder & Sharma 1974)
    double c1 = 1.44;                   ///< C_eps1 [-], > 0
    double c2 = 1.92;                   ///< C_eps2 [-], > 0
    double sigma_k = 1.0;               ///< turbulent Prandtl number of k [-], > 0
    double sigma_epsilon = 1.3;         ///< turbulent Prandtl number of eps~ [-], > 0
    double initial_k = 1e-4;            ///< uniform initial k [m^2/s^2], > 0
    double initial_dissipation = 1e-4;  ///< uniform initial eps~ [m^2/s^3], > 0
    double inflow_intensity = 0.05;     ///< I on Inflow faces [-], in (0, 1]
    double inflow_length_scale = 0.0;   ///< l on Inflow faces [m], >= 0 (0: detail/inflow.hpp)
    /// k and eps~ on Inflow faces at face point x [m] (overrides intensity and length scale).
    std::function<KEpsilonValue(const Vec3& x)> inflow;
    int max_substeps = 100000;  ///< cap on the transport sub-steps of one flow step, >= 1
  };

  static constexpr bool adds_viscosity = true;
  static constexpr bool transported = true;
  static constexpr std::string_view name() { return "LaunderSharmaKEpsilon"; }
  static constexpr const char* dissipation_label = "epsilon~";
  static constexpr const char* constants_label = "(C_mu, C1, C2, sigmas)";

  LaunderSharmaKEpsilon() : LaunderSharmaKEpsilon(Params{}) {}
  explicit LaunderSharmaKEpsilon(Params p) : params_(validated(std::move(p))) {}

  const Params& params() const { return params_; }
  /// Every constant that changes the solution, named (configuration_digest() and the coupled
  /// checkpoint's mismatch message use them; Params::inflow, a function, is not among them).
  std::vector<std::pair<std::string, double>> constants() const {
    const auto& p = params_;
    return {{"c_mu", p.c_mu},
            {"c1", p.c1},
            {"c2", p.c2},
            {"sigma_k", p.sigma_k},
            {"sigma_epsilon", p.sigma_epsilon},
            {"inflow_intensity", p.inflow_intensity},
            {"inflow_length_scale", p.inflow_length_scale},
            {"max_substeps", static_cast<double>(p.max_substeps)}};
  }

  /// The damping functions of the model at the turbulence Reynolds number Rt = k^2 / (nu eps~).
  static double f_mu(double rt) { return std::exp(-3.4 / ((1.0 + rt / 50.0) * (1.0 + rt / 50.0))); }
  static double f_2(double rt) { return 1.0 - 0.3 * std::exp(-std::min(rt * rt, 50.0)); }

  /// Allocate the fields on the engine's grid, uniform at the initial values.
  void attach(const MacGrid& grid) {
    attach_fields(grid, params_.initial_k, params_.initial_dissipation);
    for (Field3<double>* f : {&k_new_, &eps_new_, &production_, &extra_, &dk_, &de_, &nu_, &root_k_})
      *f = grid.make_field();
    for (int a = 0; a < 3; ++a) {
      zero_wall_[a] = grid.make_field();
      uc_[a] = grid.make_field();
    }
  }

  // ---- the engine's hooks (turbulence.hpp) ---------------------------------------------------
  /// eta_t at cells and edges (0 on wall edges) from the current k, eps~.
  void eddy_viscosity(const TurbulenceFlowState& s) {
    require_attached("eddy_viscosity");
    const FaceLayout& L = s.layout;
    faces_ = CellFaces(L, s.ghosts.boundary());
    update_cell_viscosity(s);
    detail::edge_eddy_viscosity(L, s.ghosts.boundary(), mut_cell_, zero_wall_, mut_edge_);
  }

  /// Advance k and eps~ by dt [s] (turbulence.hpp: after the step's viscosity is fixed).
  void advance(const TurbulenceFlowState& s, double dt) {
    require_attached("advance");
    require_positive("LaunderSharmaKEpsilon::advance", "dt", dt);
    const FaceLayout& L = s.layout;
    const double rho = s.density;
    cell_velocity(s);
    L.for_cells([&](Index i, Index j, Index k, Index q) {
      if (L.is_solid(q)) return;
      const double nu = s.molecular_viscosity[q] / rho, nut = mut_cell_[q] / rho;
      nu_[q] = nu;
      production_[q] = nut * std::max(s.shear_rate_squared[q], 0.0);
      dk_[q] = nu + nut / params_.sigma_k;
      de_[q] = nu + nut / params_.sigma_epsilon;
      double curvature = 0.0;  // sum_i sum_a (d^2 U_i / dx_a^2)^2
      for (int c = 0; c < 3; ++c)
        for (int ia = 0; ia < L.nlive(); ++ia) {
          const int a = L.live(ia);
          const double d2 = second_derivative(L, s, uc_[c], q, {i, j, k}, a, c);
          curvature += d2 * d2;
        }
      extra_[q] = 2.0 * nu * nut * curvature;
    });
    collect_inflow(s);
    const int nsub = substeps(s, dt, dk_, de_, WallScalar::zero_value);
    const double ds = dt / nsub;
    const double c1 = params_.c1, c2 = params_.c2;
    for (int sub = 0; sub < nsub; ++sub) {
      fill_ghosts(s);
      L.for_cells([&](Index, Index, Index, Index q) { root_k_[q] = std::sqrt(k_[q]); });
      wrap(s, root_k_);
      for (const auto& g : inflow_) root_k_[g.ghost] = std::sqrt(g.value.k);
      L.for_cells([&](Index, Index, Index, Index q) {
        if (L.is_solid(q)) {
          k_new_[q] = k_[q];
          eps_new_[q] = eps_[q];
          return;
        }
        const double kt =
            scalar_transport::step(L, faces_, s.velocity, k_, dk_, ds, q, WallScalar::zero_value);
        const double et =
            scalar_transport::step(L, faces_, s.velocity, eps_, de_, ds, q, WallScalar::zero_value);
        double grad2 = 0.0;  // |grad sqrt(k)|^2
        for (int ia = 0; ia < L.nlive(); ++ia) {
          const int a = L.live(ia);
          const double g = first_derivative_root_k(L, q, a);
          grad2 += g * g;
        }
        const double kq = std::max(k_[q], tiny), eq = eps_[q];
        const double d = 2.0 * nu_[q] * grad2;
        const double rate = eq / kq;  // 1 / time scale, from the old values
        const double rt = kq * kq / (nu_[q] * std::max(eq, tiny));
        const double g = production_[q];
        k_new_[q] = (kt + ds * g) / (1.0 + ds * (eq + d) / kq);
        eps_new_[q] = (et + ds * (c1 * rate * g + extra_[q])) / (1.0 + ds * c2 * f_2(rt) * rate);
      });
      std::swap(k_, k_new_);
      std::swap(eps_, eps_new_);
    }
    ++steps_;
    check(L);
    update_cell_viscosity(s);
    last_substeps_ = nsub;
  }

 private:
  static constexpr double tiny = 1e-300;

  static Params validated(Params p) {
    require_positive(name(), "c_mu", p.c_mu);
    require_positive(name(), "c1", p.c1);
    require_positive(name(), "c2", p.c2);
    require_positive(name(), "sigma_k", p.sigma_k);
    require_positive(name(), "sigma_epsilon", p.sigma_epsilon);
    require_positive(name(), "initial_k", p.initial_k);
    require_positive(name(), "initial_dissipation", p.initial_dissipation);
    require_in_range(name(), "inflow_intensity", p.inflow_intensity, 0.0, 1.0, Bound::open, Bound::closed);
    require_non_negative(name(), "inflow_length_scale", p.inflow_length_scale);
    if (p.max_substeps < 1) throw_invalid(name(), "max_substeps", p.max_substeps, "[1, inf)");
    return p;
  }

  void update_cell_viscosity(const TurbulenceFlowState& s) {
    const FaceLayout& L = s.layout;
    const double rho = s.density;
    L.for_cells([&](Index, Index, Index, Index q) {
      if (L.is_solid(q)) {
        mut_cell_[q] = 0.0;
        return;
      }
      const double nu = s.molecular_viscosity[q] / rho;
      const double e = std::max(eps_[q], tiny), k2 = k_[q] * k_[q];
      mut_cell_[q] = rho * params_.c_mu * f_mu(k2 / (nu * e)) * k2 / e;
    });
  }

  // Cell-centred velocity (the mean of the two faces), periodic ghosts wrapped.
  void cell_velocity(const TurbulenceFlowState& s) {
    const FaceLayout& L = s.layout;
    for (int c = 0; c < 3; ++c) {
      L.for_cells([&](Index, Index, Index, Index q) {
        uc_[c][q] = L.is_solid(q) ? 0.0 : 0.5 * (s.velocity[c][q] + s.velocity[c][q + L.offset(c)]);
      });
      wrap(s, uc_[c]);
    }
  }

  // The neighbour value and its distance on side `side` of cell q along a: a fluid cell (h), a
  // wall value at h/2, or zero gradient (the value of q at h) across open and inflow faces.
  struct Side {
    double value, distance;
  };

  // d^2 f / dx_a^2 at q from the quadratic through the two sides: exact for quadratics.
  static double curvature(const Side& lo, double p, const Side& hi) {
    const double dl = lo.distance, dh = hi.distance;
    return 2.0 * (lo.value / (dl * (dl + dh)) - p / (dl * dh) + hi.value / (dh * (dl + dh)));
  }
  static double slope(const Side& lo, double p, const Side& hi) {
    const double dl = lo.distance, dh = hi.distance;
    return -lo.value * dh / (dl * (dl + dh)) + p * (dh - dl) / (dl * dh) + hi.value * dl / (dh * (dl + dh));
  }

  // Velocity component c along a at fluid cell q (index idx): walls at their velocity.
  double second_derivative(const FaceLayout& L, const TurbulenceFlowState& s, const Field3<double>& f,
                           Index q, const std::array<Index, 3>& idx, int a, int c) const {
    const double h = L.h(a), p = f[q];
    std::array<Side, 2> side{};
    for (int sd = 0; sd < 2; ++sd) {
      const Index qn = sd == 0 ? q - L.stride(a) : q + L.stride(a);
      switch (faces_.kind(q, a, sd)) {
        case CellFaceKind::interior: side[sd] = {f[qn], h}; break;
        case CellFaceKind::wall: {
          double uw = 0.0;
          const bool box_face = !L.periodic(a) && idx[a] == (sd == 0 ? 0 : L.n(a) - 1);
          if (box_face)
            if (const auto* m = std::get_if<MovingWall>(&s.ghosts.boundary().at(a, sd))) uw = m->velocity[c];
          side[sd] = {uw, 0.5 * h};
          break;
        }
        default: side[sd] = {p, h}; break;
      }
    }
    return curvature(side[0], p, side[1]);
  }

  // d sqrt(k) / dx_a at q: 0 on wall faces, the face value across inflow faces, zero gradient
  // across open faces.
  double first_derivative_root_k(const FaceLayout& L, Index q, int a) const {
    const double h = L.h(a), p = root_k_[q];
    std::array<Side, 2> side{};
    for (int sd = 0; sd < 2; ++sd) {
      const Index qn = sd == 0 ? q - L.stride(a) : q + L.stride(a);
      switch (faces_.kind(q, a, sd)) {
        case CellFaceKind::interior: side[sd] = {root_k_[qn], h}; break;
        case CellFaceKind::wall: side[sd] = {0.0, 0.5 * h}; break;
        case CellFaceKind::inflow: side[sd] = {root_k_[qn], 0.5 * h}; break;
        default: side[sd] = {p, h}; break;
      }
    }
    return slope(side[0], p, side[1]);
  }

  friend class detail::TwoEquationState<LaunderSharmaKEpsilon>;
  Params params_;
  Field3<double> k_new_, eps_new_, production_, extra_, dk_, de_, nu_, root_k_;
  std::array<Field3<double>, 3> zero_wall_, uc_;
};

}  // namespace proppant::cfd
