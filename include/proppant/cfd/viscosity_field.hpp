#pragma once
/// \file
/// The viscosity of the flow engine: the only caller of the rheology (2.5)-(2.7) and turbulence
/// policies. For a constant viscosity it holds one number; for a shear-dependent one it holds
/// eta at cell centres and on the three edge families, evaluated once per step from the velocity
/// extrapolated to the mid-step, and the explicit transposed stress div(eta grad u^T) / rho.
///
/// Shear rate (2.6)-(2.7): gamma^2 = 2 sum_i (d_i u_i)^2 + sum_{i<j} e_ij^2, the diagonal part at
/// cell centres, e_ij = d_j u_i + d_i u_j exactly on its own edges (family p = the edges parallel
/// to axis p, spanned by the other two axes) and averaged from the four surrounding edges
/// elsewhere. A face inside a solid mirrors its fluid neighbour (the wall half-way), as in the
/// viscous flux.
///
/// Mid-step: ue = u^n + (dt / 2 dt_old)(u^n - u^{n-1}) (first step: u^n) gives eta^{n+1/2} and the
/// transposed stress at t^{n+1/2}, so that both the Crank-Nicolson diffusion and the explicit
/// stress are centred: second order in time (a viscosity lagged at t^n makes it first order).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/stencils.hpp"
#include "proppant/cfd/turbulence.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/rheology/concepts.hpp"

namespace proppant::cfd {

/// Viscosity of a fluid policy and a turbulence policy on the MAC grid.
template <rheology::Rheology Fluid, TurbulenceModel Turbulence = NoTurbulence>
class ViscosityField {
 public:
  /// True when eta is one number (Newtonian, laminar): no field, no per-step update.
  static constexpr bool constant = !Fluid::shear_dependent && !Turbulence::adds_viscosity;

  ViscosityField(const MacGrid& grid, Fluid fluid, Turbulence turbulence)
      : fluid_(std::move(fluid)), turbulence_(std::move(turbulence)) {
    if constexpr (constant) {
      eta_const_ = fluid_.viscosity(0.0);
      require_positive("IncompressibleFlow", "viscosity", eta_const_);
    } else {
      eta_cell_ = grid.make_field();
      total_ = grid.make_field();
      for (int c = 0; c < 3; ++c) {
        eta_edge_[c] = grid.make_field();
        g_cell_[c] = grid.make_field();
        u_prev_[c] = grid.make_field();
        stress_t_[c] = grid.make_field();
      }
    }
  }

  const Fluid& fluid() const { return fluid_; }
  const Turbulence& turbulence() const { return turbulence_; }
  /// The constant viscosity [Pa s] (0 for a variable one).
  double eta_const() const { return eta_const_; }
  /// Viscosity at cell q [Pa s].
  double at_cell(Index q) const {
    if constexpr (constant) {
      return eta_const_;
    } else {
      return eta_cell_[q];
    }
  }
  /// min(max |eta jump between neighbour fluid cells|, eta_max - eta_min) [Pa s] (variable only).
  double range() const { return eta_range_; }
  /// The explicit transposed stress div(eta grad ue^T) / rho on the c faces [m/s^2].
  const Field3<double>& transposed_stress(int c) const { return stress_t_[c]; }
  const Field3<double>& cell_field() const { return eta_cell_; }
  const std::array<Field3<double>, 3>& edge_fields() const { return eta_edge_; }

  /// div(eta grad x_c) at c-face q (the implicit part of the viscous term).
  double diffusion(const FaceLayout& L, int c, const Field3<double>& x, Index q) const {
    if constexpr (constant) {
      return stencil::diffusion(L, eta_const_, c, x, q);
    } else {
      return stencil::diffusion(L, eta_cell_, eta_edge_, c, x, q);
    }
  }

  /// eta and the transposed stress at t^{n+1/2} from u^n and the previous step's u^{n-1}
  /// (has_old: a previous step exists, of length dt_old); skips components marked dormant.
  void midstep(const FaceLayout& L, const GhostFiller& ghosts, const VelocityField& u, double dt,
               double dt_old, bool has_old, double density, const std::array<bool, 3>& dormant) {
    static_assert(!constant, "ViscosityField::midstep: a constant viscosity has no mid-step update");
    if (has_old) {
      const double half_r = 0.5 * dt / dt_old;
      for (int c = 0; c < 3; ++c) {
        Field3<double>& ext = u_prev_[c];
        const Field3<double>& now = u[c];
        for (Index q = 0; q < now.storage_size(); ++q) ext[q] = now[q] + half_r * (now[q] - ext[q]);
      }
    }
    const VelocityField& ue = has_old ? u_prev_ : u;
    update(L, ghosts, ue, density);
    const double inv_rho = 1.0 / density;
    for (int c = 0; c < 3; ++c)
      if (!dormant[c])
        L.for_active(c, [&](Index q) {
          stress_t_[c][q] = inv_rho * stencil::transposed_stress(L, eta_cell_, eta_edge_, ue, c, q);
        });
    for (int c = 0; c < 3; ++c) u_prev_[c] = u[c];
  }

  /// Viscosity at cell centres and on the edges from the shear rate of u.
  void update(const FaceLayout& L, const GhostFiller& ghosts, const VelocityField& u, double density) {
    static_assert(!constant, "ViscosityField::update: a constant viscosity has no field");
    // Edge family pidx first holds e_ab^2 and is then overwritten by the edge viscosity. Cell
    // fields: total gamma^2 and the cell average of each family's e_ab^2.
    std::array<Field3<double>*, 3> e2{&eta_edge_[0], &eta_edge_[1], &eta_edge_[2]};
    for (int pidx = 0; pidx < 3; ++pidx) {
      const int a = pidx == 0 ? 1 : 0;
      const int b = pidx == 2 ? 1 : 2;
      const Index sa = L.offset(a), sb = L.offset(b);
      Field3<double>& out = *e2[pidx];
      std::array<Index, 3> hi{L.n(0), L.n(1), L.n(2)};
      hi[a] += L.trivial(a) ? 0 : 1;
      hi[b] += L.trivial(b) ? 0 : 1;
      for (Index k = 0; k < hi[2]; ++k)
        for (Index j = 0; j < hi[1]; ++j)
          for (Index i = 0; i < hi[0]; ++i) {
            const Index q = L.linear(i, j, k);
            const double eab =
                (stencil::pair_value(L, u[a], a, q, q - sb) - stencil::pair_value(L, u[a], a, q - sb, q)) /
                    L.h(b) +
                (stencil::pair_value(L, u[b], b, q, q - sa) - stencil::pair_value(L, u[b], b, q - sa, q)) /
                    L.h(a);
            out[q] = eab * eab;
          }
    }
    double eta_min = std::numeric_limits<double>::infinity(), eta_max = 0.0;
    const double hmin = std::min({L.h(0), L.h(1), L.h(2)});
    auto eta_of = [&](double gamma2) {
      const double g = std::sqrt(std::max(gamma2, 0.0));
      double e = fluid_.viscosity(g);
      if constexpr (Turbulence::adds_viscosity) e += turbulence_.eddy_viscosity(g, density, hmin);
      return e;
    };
    // Cell pass: 2 sum (d_i u_i)^2 plus the edge averages; eta_cell from the full gamma^2.
    L.for_cells([&](Index, Index, Index, Index q) {
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double g = (u[a][q + L.offset(a)] - u[a][q]) / L.h(a);
        d2 += 2.0 * g * g;
      }
      double g2 = d2;
      for (int pidx = 0; pidx < 3; ++pidx) {
        const double gp = cell_average_of_edge(L, *e2[pidx], pidx, q);
        g_cell_[pidx][q] = gp;
        g2 += gp;
      }
      total_[q] = g2;
      const double e = eta_of(g2);
      eta_cell_[q] = L.is_solid(q) ? 0.0 : e;
      if (!L.is_solid(q)) {
        eta_min = std::min(eta_min, e);
        eta_max = std::max(eta_max, e);
      }
    });
    ghosts.cell_neumann(eta_cell_);
    ghosts.cell_neumann(total_);
    for (int pidx = 0; pidx < 3; ++pidx) ghosts.cell_neumann(g_cell_[pidx]);
    // Edge pass.
    for (int pidx = 0; pidx < 3; ++pidx) {
      const int a = pidx == 0 ? 1 : 0;
      const int b = pidx == 2 ? 1 : 2;
      const Index sa = L.offset(a), sb = L.offset(b);
      std::array<Index, 3> hi{L.n(0), L.n(1), L.n(2)};
      hi[a] += L.trivial(a) ? 0 : 1;
      hi[b] += L.trivial(b) ? 0 : 1;
      Field3<double>& out = eta_edge_[pidx];
      for (Index k = 0; k < hi[2]; ++k)
        for (Index j = 0; j < hi[1]; ++j)
          for (Index i = 0; i < hi[0]; ++i) {
            const Index q = L.linear(i, j, k);
            const std::array<Index, 4> cells{q, q - sa, q - sb, q - sa - sb};
            double rest = 0.0;
            for (Index cq : cells) rest += total_[cq] - g_cell_[pidx][cq];
            out[q] = eta_of(out[q] + 0.25 * rest);
          }
      if (L.periodic(a) && !L.trivial(a)) ghosts.wrap(out, a);
      if (L.periodic(b) && !L.trivial(b)) ghosts.wrap(out, b);
      const int cax = 3 - a - b;
      if (L.periodic(cax) && !L.trivial(cax)) ghosts.wrap(out, cax);
    }
    // The explicit transposed stress of a solenoidal field is grad(eta) . grad(u)^T: its
    // stiffness is set by the viscosity jump between neighbouring cells, not by eta itself.
    double jump = 0.0;
    L.for_cells([&](Index, Index, Index, Index q) {
      if (L.is_solid(q)) return;
      for (int ia = 0; ia < L.nlive(); ++ia) {
        const Index qn = q + L.offset(L.live(ia));
        if (!L.is_solid(qn)) jump = std::max(jump, std::abs(eta_cell_[qn] - eta_cell_[q]));
      }
    });
    eta_range_ = std::min(jump, eta_max - eta_min);
  }

 private:
  // Average of an edge-family field over the four edges of cell q.
  static double cell_average_of_edge(const FaceLayout& L, const Field3<double>& e, int pidx, Index q) {
    const int a = pidx == 0 ? 1 : 0;
    const int b = pidx == 2 ? 1 : 2;
    const Index sa = L.offset(a), sb = L.offset(b);
    return 0.25 * (e[q] + e[q + sa] + e[q + sb] + e[q + sa + sb]);
  }

  Fluid fluid_;
  Turbulence turbulence_;
  double eta_const_ = 0.0;
  double eta_range_ = 0.0;
  Field3<double> eta_cell_, total_;
  std::array<Field3<double>, 3> eta_edge_, g_cell_;
  // u^{n-1}, overwritten by the mid-step extrapolation while eta is evaluated, then u^n again.
  std::array<Field3<double>, 3> u_prev_;
  std::array<Field3<double>, 3> stress_t_;
};

}  // namespace proppant::cfd
