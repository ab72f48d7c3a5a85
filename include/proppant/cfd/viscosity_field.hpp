#pragma once
/// \file
/// The viscosity of the flow engine: the only caller of the rheology (2.5)-(2.7) and turbulence
/// policies. For a constant viscosity it holds one number; for a shear-dependent one it holds
/// eta at cell centres and on the three edge families, evaluated once per step from the velocity
/// extrapolated to the mid-step, and splits the viscous term into an implicit reference part
/// and an explicit remainder.
///
/// Shear rate (2.6)-(2.7): gamma^2 = 2 sum_i (d_i u_i)^2 + sum_{i<j} e_ij^2, the diagonal part at
/// cell centres, e_ij = d_j u_i + d_i u_j exactly on its own edges (family p = the edges parallel
/// to axis p, spanned by the other two axes) and averaged from the four surrounding edges
/// elsewhere. A face inside a solid mirrors its fluid neighbour (the wall half-way), as in the
/// viscous flux.
///
/// Splitting. The viscous term V(u) = div(eta (grad u + grad u^T)) = D(u) + T(u), D = div(eta
/// grad .), T = div(eta grad .^T), is written V = R(u) + [V(u) - R(u)] with a reference R taken by
/// Crank-Nicolson and the remainder V - R explicitly, at the velocity ue extrapolated to the
/// mid-step, ue = u^n + (dt / 2 dt_old)(u^n - u^{n-1}) (first step: u^n). Both parts are centred
/// at t^{n+1/2}: second order in time. For a scalar mode with implicit rate a_R and true rate a
/// this scheme is stable for every dt when 0 <= a <= a_R (the amplification roots have modulus
/// <= 1 for a / a_R in [0, 1], checked on a grid of a_R up to 1e5): R must dominate V.
///   - ViscousSplitting::local (default): R = 2 D. For a solenoidal field the Cauchy-Schwarz
///     bound |int eta grad u : grad u^T| <= int eta |grad u|^2 gives 0 <= -<u, V u> <= -2 <u, D u>,
///     so R dominates V whatever the viscosity contrast, and the step is limited by advection
///     only. R has variable coefficients: conjugate gradients (Jacobi-preconditioned).
///   - ViscousSplitting::constant: R = eta_ref L with eta_ref = 2 max eta (the same bound with a
///     constant), which the FFT solves directly on an unmasked box; but for a / a_R << 1 the
///     scheme relaxes at a / (2 a_R) per step instead of a, so with a large viscosity contrast
///     (a power-law plug at the shear-rate cut-off) transients and the approach to steady state
///     are slowed by up to eta_ref / eta: use it for mild contrasts only (docs/cfd.md).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "proppant/cfd/detail/flow_checkpoint.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/stencils.hpp"
#include "proppant/cfd/turbulence.hpp"
#include "proppant/cfd/viscosity_factor.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/rheology/concepts.hpp"

namespace proppant::cfd {

/// How a shear-dependent viscosity is split between the implicit and explicit parts (see above).
enum class ViscousSplitting {
  local,    ///< implicit 2 div(eta grad u), variable coefficients (conjugate gradients)
  constant  ///< implicit 2 max(eta) L (FFT where the box allows it)
};

/// Viscosity of a fluid policy and a turbulence policy on the MAC grid.
template <rheology::Rheology Fluid, TurbulenceModel Turbulence = NoTurbulence>
class ViscosityField {
 public:
  /// True when eta is one number (Newtonian, laminar): no field, no per-step update.
  static constexpr bool constant = !Fluid::shear_dependent && !Turbulence::adds_viscosity;
  /// True for a closure with its own fields (k-epsilon): turbulence.hpp.
  static constexpr bool transported = is_transported_turbulence<Turbulence>;
  /// True for a fluid with a per-cell viscosity factor (viscosity_factor.hpp).
  static constexpr bool has_factor = has_cell_factor<Fluid>;

  ViscosityField(const MacGrid& grid, Fluid fluid, Turbulence turbulence,
                 ViscousSplitting splitting = ViscousSplitting::local)
      : fluid_(std::move(fluid)), turbulence_(std::move(turbulence)), splitting_(splitting) {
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
        explicit_[c] = grid.make_field();
      }
      if constexpr (transported) {
        eta_mol_ = grid.make_field();
        turbulence_.attach(grid);
      }
      if constexpr (has_factor) {
        factor_ = grid.make_field();
        factor_.fill(1.0);
      }
    }
  }

  /// The per-cell viscosity factor (cell-centred; has_factor only), read at the next update.
  Field3<double>& factor() requires has_factor { return factor_; }
  const Field3<double>& factor() const requires has_factor { return factor_; }

  const Fluid& fluid() const { return fluid_; }
  const Turbulence& turbulence() const { return turbulence_; }
  Turbulence& turbulence() { return turbulence_; }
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
  /// Largest fluid viscosity of the last update [Pa s] (variable only).
  double max_viscosity() const { return eta_max_; }
  ViscousSplitting splitting() const { return splitting_; }
  /// Whether the implicit operator has one constant coefficient (FFT-solvable on a box).
  bool implicit_is_constant() const { return constant || splitting_ == ViscousSplitting::constant; }
  /// That coefficient [Pa s]: eta, or the reference 2 max(eta) of the constant splitting.
  double implicit_eta() const { return constant ? eta_const_ : eta_ref_; }
  /// The explicit viscous remainder (V - R)(ue) / rho on the c faces [m/s^2] (variable only).
  const Field3<double>& explicit_part(int c) const { return explicit_[c]; }
  const Field3<double>& cell_field() const { return eta_cell_; }
  const std::array<Field3<double>, 3>& edge_fields() const { return eta_edge_; }

  /// Checkpoint of the shear-dependent state (detail/flow_checkpoint.hpp); nothing when constant.
  /// A transported closure saves its own fields (k, epsilon) first; one without save/load is
  /// refused, not lost.
  static constexpr bool turbulence_saves =
      requires(const Turbulence& t, Turbulence& m, io::BinaryOut& o, io::BinaryIn& i) {
    t.save(o);
    m.load(i);
  };
  void save(io::BinaryOut& out) const {
    if constexpr (transported) {
      if constexpr (turbulence_saves)
        turbulence_.save(out);
      else
        throw IoError("IncompressibleFlow checkpoint: turbulence = " + std::string(Turbulence::name()) +
                      " carries transported fields that it has no save/load for");
    }
    if constexpr (has_factor) detail::put_field(out, factor_);
    if constexpr (!constant) {
      out << eta_max_ << eta_ref_;
      detail::put_field(out, eta_cell_);
      for (int c = 0; c < 3; ++c) {
        detail::put_field(out, eta_edge_[c]);
        detail::put_field(out, u_prev_[c]);
        detail::put_field(out, explicit_[c]);
      }
    }
  }
  void load(io::BinaryIn& in) {
    if constexpr (transported) {
      if constexpr (turbulence_saves)
        turbulence_.load(in);
      else
        throw IoError("IncompressibleFlow checkpoint: turbulence = " + std::string(Turbulence::name()) +
                      " carries transported fields that it has no save/load for");
    }
    if constexpr (has_factor) detail::get_field(in, factor_, "viscosity factor");
    if constexpr (!constant) {
      in >> eta_max_ >> eta_ref_;
      detail::get_field(in, eta_cell_, "eta");
      for (int c = 0; c < 3; ++c) {
        detail::get_field(in, eta_edge_[c], "edge eta");
        detail::get_field(in, u_prev_[c], "u^{n-1}");
        detail::get_field(in, explicit_[c], "explicit viscous remainder");
      }
    }
  }

  /// The implicit viscous operator R(x)_c at c-face q [Pa s / m^2 * (units of x)].
  double diffusion(const FaceLayout& L, int c, const Field3<double>& x, Index q) const {
    if constexpr (constant) {
      return stencil::diffusion(L, eta_const_, c, x, q);
    } else {
      if (splitting_ == ViscousSplitting::constant) return stencil::diffusion(L, eta_ref_, c, x, q);
      return local_factor * stencil::diffusion(L, eta_cell_, eta_edge_, c, x, q);
    }
  }
  /// The diagonal of R at c-face q (interior stencil; ghost mirrors left out): for a Jacobi
  /// preconditioner.
  double diffusion_diagonal(const FaceLayout& L, int c, Index q) const {
    if constexpr (constant) {
      return stencil::diffusion_diagonal(L, eta_const_, c, q);
    } else {
      if (splitting_ == ViscousSplitting::constant) return stencil::diffusion_diagonal(L, eta_ref_, c, q);
      return local_factor * stencil::diffusion_diagonal(L, eta_cell_, eta_edge_, c, q);
    }
  }

  /// eta and the explicit remainder at t^{n+1/2} from u^n and the previous step's u^{n-1}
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
          // (V - R)(ue) = T(ue) + D(ue) - R(ue).
          const double t = stencil::transposed_stress(L, eta_cell_, eta_edge_, ue, c, q);
          const double d = stencil::diffusion(L, eta_cell_, eta_edge_, c, ue[c], q);
          const double r = diffusion(L, c, ue[c], q);
          explicit_[c][q] = inv_rho * (t + d - r);
        });
    // A transported closure moves its fields over the step with the mid-step velocity.
    if constexpr (transported)
      turbulence_.advance(TurbulenceFlowState{L, ghosts, ue, total_, eta_mol_, density}, dt);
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
    double eta_max = 0.0;
    const double hmin = L.h_min();
    // factor: the cell or edge viscosity factor (1 for a plain fluid, folded away at compile time).
    auto eta_of = [&](double gamma2, double factor) {
      const double g = std::sqrt(std::max(gamma2, 0.0));
      double e = fluid_.viscosity(g);
      if constexpr (has_factor) e *= factor;
      if constexpr (Turbulence::adds_viscosity && !transported)
        e += turbulence_.eddy_viscosity(g, density, hmin);
      return e;
    };
    [[maybe_unused]] double edge_order = -1.0;
    if constexpr (has_factor) {
      check_factor(L, ghosts);
      edge_order = fluid_.edge_mean_order();
    }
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
      double f = 1.0;
      if constexpr (has_factor) f = factor_[q];
      const double e = eta_of(g2, f);
      eta_cell_[q] = L.is_solid(q) ? 0.0 : e;
      if (!L.is_solid(q)) eta_max = std::max(eta_max, e);
    });
    if constexpr (transported) {
      // eta_cell_ holds the fluid's viscosity here; the closure reads it, then eta_t is added.
      eta_mol_ = eta_cell_;
      turbulence_.eddy_viscosity(TurbulenceFlowState{L, ghosts, u, total_, eta_mol_, density});
      eta_max = 0.0;
      L.for_cells([&](Index, Index, Index, Index q) {
        if (L.is_solid(q)) return;
        eta_cell_[q] += turbulence_.cell_eddy_viscosity(q);
        eta_max = std::max(eta_max, eta_cell_[q]);
      });
    }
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
            double f = 1.0;
            if constexpr (has_factor) {
              // The power mean of order p of the four cells (see viscosity_factor.hpp).
              double sum = 0.0;
              if (edge_order == -1.0) {
                for (Index cq : cells) sum += 1.0 / factor_[cq];
                f = 4.0 / sum;
              } else {
                for (Index cq : cells) sum += std::pow(factor_[cq], edge_order);
                f = std::pow(0.25 * sum, 1.0 / edge_order);
              }
            }
            double e = eta_of(out[q] + 0.25 * rest, f);
            if constexpr (transported) e += turbulence_.edge_eddy_viscosity(pidx, q);
            out[q] = e;
            // An edge next to a fluid cell carries a tangential flux: it counts for the reference.
            bool fluid = false;
            for (Index cq : cells) fluid = fluid || !L.is_solid(cq);
            if (fluid) eta_max = std::max(eta_max, out[q]);
          }
      if (L.periodic(a) && !L.trivial(a)) ghosts.wrap(out, a);
      if (L.periodic(b) && !L.trivial(b)) ghosts.wrap(out, b);
      const int cax = 3 - a - b;
      if (L.periodic(cax) && !L.trivial(cax)) ghosts.wrap(out, cax);
    }
    eta_max_ = eta_max;
    eta_ref_ = local_factor * eta_max;
  }

 private:
  // Average of an edge-family field over the four edges of cell q.
  static double cell_average_of_edge(const FaceLayout& L, const Field3<double>& e, int pidx, Index q) {
    const int a = pidx == 0 ? 1 : 0;
    const int b = pidx == 2 ? 1 : 2;
    const Index sa = L.offset(a), sb = L.offset(b);
    return 0.25 * (e[q] + e[q + sa] + e[q + sb] + e[q + sa + sb]);
  }

  // The factor must be positive and finite in every fluid cell (a solid cell's is not read for
  // its own viscosity, but may enter an edge mean: it must be positive too); ghosts follow the
  // cells (periodic wrap, zero gradient at walls).
  void check_factor(const FaceLayout& L, const GhostFiller& ghosts) requires has_factor {
    L.for_cells([&](Index i, Index j, Index k, Index q) {
      const double f = factor_[q];
      if (!(f > 0.0 && std::isfinite(f)))
        throw InvalidParameter("IncompressibleFlow: viscosity factor = " + std::to_string(f) + " at cell (" +
                               std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) +
                               ") is outside (0, inf)");
    });
    ghosts.cell_neumann(factor_);
  }

  // R = 2 D bounds V = D + T for solenoidal fields (see the file comment).
  static constexpr double local_factor = 2.0;

  Fluid fluid_;
  Turbulence turbulence_;
  ViscousSplitting splitting_ = ViscousSplitting::local;
  double eta_const_ = 0.0;
  double eta_max_ = 0.0;
  double eta_ref_ = 0.0;
  Field3<double> eta_cell_, total_;
  Field3<double> eta_mol_;  // the fluid's viscosity at cells (transported closures only)
  Field3<double> factor_;   // the per-cell viscosity factor (has_factor only)
  std::array<Field3<double>, 3> eta_edge_, g_cell_;
  // u^{n-1}, overwritten by the mid-step extrapolation while eta is evaluated, then u^n again.
  std::array<Field3<double>, 3> u_prev_;
  std::array<Field3<double>, 3> explicit_;  // (V - R)(ue) / rho
};

}  // namespace proppant::cfd
