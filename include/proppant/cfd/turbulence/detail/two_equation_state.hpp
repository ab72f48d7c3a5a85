#pragma once
/// \file
/// What the two transported k-epsilon closures (k_epsilon.hpp, launder_sharma.hpp) share: k and
/// epsilon at cell centres (ghosts included), the eddy viscosity at cells and edges, the step
/// counters, read access, set_state, the checkpoint, the inflow ghosts, the transport's sub-step
/// count and the positivity check. The closure derives from TwoEquationState<Model> (CRTP) and
/// supplies name(), params() (c_mu, the inflow settings, max_substeps), constants() (every constant
/// that changes its solution, named: the checkpoint's digest and its mismatch message), and the
/// labels dissipation_label ("epsilon" or "epsilon~") and constants_label (for the checkpoint).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "proppant/cfd/detail/flow_checkpoint.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/turbulence.hpp"
#include "proppant/cfd/turbulence/detail/inflow.hpp"
#include "proppant/cfd/turbulence/scalar_transport.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/io/checkpoint.hpp"

namespace proppant::cfd::detail {

template <class Model>
class TwoEquationState {
 public:
  /// eta_t at cell q [Pa s] (as of the last eddy_viscosity or advance call).
  double cell_eddy_viscosity(Index q) const { return mut_cell_[q]; }
  /// eta_t at edge q of family p [Pa s].
  double edge_eddy_viscosity(int family, Index q) const { return mut_edge_[family][q]; }

  // ---- read access ---------------------------------------------------------------------------
  const Field3<double>& kinetic_energy() const { return k_; }
  /// The model's dissipation variable (Model::dissipation_label).
  const Field3<double>& dissipation() const { return eps_; }
  const Field3<double>& cell_eddy_viscosity_field() const { return mut_cell_; }
  double kinetic_energy(Index i, Index j, Index k) const { return k_(i, j, k); }
  double dissipation(Index i, Index j, Index k) const { return eps_(i, j, k); }
  /// Sub-steps of the last advance.
  int last_substeps() const { return last_substeps_; }

  /// Set k and the dissipation from f(cell centre) -> KEpsilonValue (both > 0) in every cell.
  template <class F>
  void set_state(F&& f) {
    require_attached("set_state");
    for (Index kk = 0; kk < grid_.cells(2); ++kk)
      for (Index j = 0; j < grid_.cells(1); ++j)
        for (Index i = 0; i < grid_.cells(0); ++i) {
          const KEpsilonValue v = f(grid_.cell_centre(i, j, kk));
          if (!(v.k > 0.0) || !std::isfinite(v.k))
            throw_invalid(Model::name(), "k (set_state)", v.k, "(0, inf)");
          if (!(v.dissipation > 0.0) || !std::isfinite(v.dissipation))
            throw_invalid(Model::name(), "dissipation (set_state)", v.dissipation, "(0, inf)");
          const Index q = k_.linear(i, j, kk);
          k_[q] = v.k;
          eps_[q] = v.dissipation;
        }
  }

  // ---- checkpoint (the flow engine's save/load carries it: viscosity_field.hpp) --------------
  /// Digest of the closure's name and constants() (Params::inflow, a function, is not in it).
  /// The coupled solver's checkpoint header includes it (solver/detail/solver_checkpoint.hpp),
  /// so a file of other constants is refused before any state is read.
  std::uint64_t configuration_digest() const {
    io::BinaryOut b;
    b << std::string(Model::name());
    for (const auto& [name, value] : model().constants()) b << name << value;
    return io::detail::fnv1a(b.bytes());
  }

  /// k, the dissipation (whole fields, ghosts included, raw doubles), the step counters and a
  /// digest of the constants: what the next step reads (the rest is recomputed at its start).
  void save(io::BinaryOut& out) const {
    out << configuration_digest() << steps_ << last_substeps_;
    put_field(out, k_);
    put_field(out, eps_);
  }
  /// Restore what save() wrote; refuses another model's constants (IoError).
  void load(io::BinaryIn& in) {
    require_attached("load");
    in.expect(configuration_digest(), std::string(Model::name()) + " constants " + Model::constants_label);
    in >> steps_ >> last_substeps_;
    get_field(in, k_, "k");
    get_field(in, eps_, Model::dissipation_label);
  }

 protected:
  /// Allocate k and the dissipation (uniform at k0, eps0) and the eddy viscosities on `grid`.
  void attach_fields(const MacGrid& grid, double k0, double eps0) {
    grid_ = grid;
    k_ = grid.make_field(k0);
    eps_ = grid.make_field(eps0);
    mut_cell_ = grid.make_field();
    for (auto& e : mut_edge_) e = grid.make_field();
    attached_ = true;
  }

  void require_attached(const char* what) const {
    if (!attached_)
      throw InvalidParameter(std::string(Model::name()) + "::" + what +
                             ": the model is not attached to a grid (the flow engine attaches it)");
  }

  /// Collect the ghost cells beyond Inflow faces with their k and dissipation (params().inflow,
  /// or intensity and length scale: inflow.hpp).
  void collect_inflow(const TurbulenceFlowState& s) {
    const auto& p = model().params();
    turbulence_inflow(s, grid_, p.c_mu, p.inflow_intensity, p.inflow_length_scale, p.inflow, Model::name(),
                      inflow_);
  }

  /// Periodic ghosts of f wrapped (one-cell periodic axes need none).
  static void wrap(const TurbulenceFlowState& s, Field3<double>& f) {
    for (int a = 0; a < 3; ++a)
      if (s.layout.periodic(a) && !s.layout.trivial(a)) s.ghosts.wrap(f, a);
  }
  /// k and the dissipation with their periodic and inflow ghosts, for one transport sub-step.
  void fill_ghosts(const TurbulenceFlowState& s) {
    wrap(s, k_);
    wrap(s, eps_);
    for (const auto& g : inflow_) {
      k_[g.ghost] = g.value.k;
      eps_[g.ghost] = g.value.dissipation;
    }
  }

  /// Sub-steps of the explicit transport over dt [s] with diffusivities dk, de [m^2/s], each
  /// a convex combination (dt_sub * rate <= 1/1.05); InstabilityError above max_substeps.
  int substeps(const TurbulenceFlowState& s, double dt, const Field3<double>& dk, const Field3<double>& de,
               WallScalar wall) const {
    const FaceLayout& L = s.layout;
    const CellFaces& F = faces_;
    double max_rate = 0.0;
    L.for_cells([&](Index, Index, Index, Index q) {
      if (L.is_solid(q)) return;
      const double r = std::max(scalar_transport::rate(L, F, s.velocity, dk, q, wall),
                                scalar_transport::rate(L, F, s.velocity, de, q, wall));
      max_rate = std::max(max_rate, r);
    });
    const double needed = std::ceil(1.05 * dt * max_rate);
    const int cap = model().params().max_substeps;
    if (needed > cap)
      throw InstabilityError(std::string(Model::name()) + ": the transport of k and epsilon needs " +
                             proppant::detail::format_value(needed) +
                             " sub-steps in one flow step of dt = " + proppant::detail::format_value(dt) +
                             " s (max_substeps = " + std::to_string(cap) + "); reduce the time step");
    return std::max(1, static_cast<int>(needed));
  }

  /// InstabilityError at the first fluid cell where k or the dissipation is not finite and > 0.
  void check(const FaceLayout& L) const {
    L.for_cells([&](Index i, Index j, Index k, Index q) {
      if (L.is_solid(q)) return;
      if (std::isfinite(k_[q]) && std::isfinite(eps_[q]) && k_[q] > 0.0 && eps_[q] > 0.0) return;
      std::ostringstream os;
      os << Model::name() << ": k = " << k_[q] << ", " << Model::dissipation_label << " = " << eps_[q]
         << " at cell (" << i << ", " << j << ", " << k << ") after turbulence step " << steps_ << " (k and "
         << Model::dissipation_label << " must stay finite and positive)";
      throw InstabilityError(os.str());
    });
  }

  MacGrid grid_{{1, 1, 1}, Vec3(1.0, 1.0, 1.0)};
  bool attached_ = false;
  Field3<double> k_, eps_, mut_cell_;
  std::array<Field3<double>, 3> mut_edge_;
  CellFaces faces_;
  std::vector<TurbulenceInflowGhost> inflow_;
  long steps_ = 0;
  int last_substeps_ = 0;

 private:
  const Model& model() const { return static_cast<const Model&>(*this); }
};

}  // namespace proppant::cfd::detail
