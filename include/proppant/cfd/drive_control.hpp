#pragma once
/// \file
/// Drive control of a periodic box (periodic_drive.hpp): the driving gradient G = -d<p>/dx
/// [Pa/m] that enters the predictor as a uniform body force, and the flow-rate controller.
///
/// FlowRateControl hits its target in the step it acts (issue 9, defect 4). <u> is the mean over
/// the driven component's fluid faces. The projection P of a step is linear for a fixed mask, so
/// the correction is applied after it, along the projected response w = P e to a uniform unit
/// velocity e on the fluid faces (the impulse of a unit mean pressure gradient):
///
///     u <- u + delta w,   delta = (U - <u>) / <w>,   p <- p + delta (rho / dt) psi,
///     G <- G + rho delta / dt,
///
/// with psi the potential of the response (L psi = div e, w = e - grad psi; the pressure and the
/// velocity are then exactly those of a projection of u* + delta e). Without a mask, and with the
/// immersed solid treatment (whose box projection leaves a uniform field unchanged), w = 1 on
/// every stored face of the component, solid faces included (their slip then grows by delta,
/// which the next predictor removes with the rest), psi = 0 and <w> = 1: no extra solve. With
/// the exact treatment w and psi cost one masked Poisson solve per mask (cached, refreshed when
/// the mask changes). So <u> = U to round-off after every step, whatever the obstruction.

#include <string>
#include <utility>
#include <variant>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/ghosts.hpp"
#include "proppant/cfd/mac_grid.hpp"
#include "proppant/cfd/periodic_drive.hpp"
#include "proppant/cfd/projection.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// Fluid-face mean of the velocity component c [m/s].
inline double bulk_velocity(const FaceLayout& L, const Field3<double>& uc, int c) {
  double sum = 0.0;
  Index count = 0;
  L.for_faces(c, false, [&](Index, Index, Index, Index q) {
    if (L.flag(c, q) == FaceFlag::active) {
      sum += uc[q];
      ++count;
    }
  });
  return count > 0 ? sum / static_cast<double>(count) : 0.0;
}

/// The drive of one engine and its controller state.
class DriveControl {
 public:
  /// Validate and install a drive (its axis must be periodic).
  void set(PeriodicDrive drive, const FaceLayout& L) {
    if (const auto* fr = std::get_if<FlowRateControl>(&drive)) {
      require_in_range("IncompressibleFlow", "FlowRateControl.axis", fr->axis, 0, 2);
      require_finite("IncompressibleFlow", "FlowRateControl.bulk_velocity", fr->bulk_velocity);
      if (!L.periodic(fr->axis))
        throw_invalid("IncompressibleFlow", "FlowRateControl.axis (must be a periodic axis)", fr->axis,
                      "periodic axes of the box");
    } else if (const auto* g = std::get_if<MeanPressureGradient>(&drive)) {
      for (int a = 0; a < 3; ++a)
        require_finite("IncompressibleFlow", "MeanPressureGradient.gradient[" + std::to_string(a) + "]",
                       g->gradient[a]);
    }
    drive_ = std::move(drive);
    gradient_ = Vec3::Zero();
    if (const auto* g = std::get_if<MeanPressureGradient>(&drive_)) gradient_ = g->gradient;
  }

  const PeriodicDrive& drive() const { return drive_; }
  /// The driving gradient -d<p>/dx [Pa/m] applied in the last step (controller output).
  const Vec3& gradient() const { return gradient_; }
  /// Uniform body force on component c [N/m^3].
  double force(int c) const { return gradient_[c]; }
  /// The flow-rate controller, if any.
  const FlowRateControl* flow_rate() const { return std::get_if<FlowRateControl>(&drive_); }
  /// Whether the drive pushes component c (a driven component is never dormant).
  bool drives(int c) const {
    if (gradient_[c] != 0.0) return true;
    const auto* fr = flow_rate();
    return fr && fr->axis == c;
  }

  /// The controller's correction after the projection of a step of dt [s] (no-op without
  /// FlowRateControl); u and p are the projected velocity and the updated pressure (ghosts are
  /// refilled by the caller). corr: the projection's rotational coefficient.
  void apply_flow_rate_control(const MacGrid& grid, const FaceLayout& L, const GhostFiller& ghosts,
                               Projection& projection, VelocityField& u, Field3<double>& p, double dt,
                               double density, double corr, double time, bool immersed) {
    const auto* fr = flow_rate();
    if (fr == nullptr) return;
    const int c = fr->axis;
    const double miss = fr->bulk_velocity - bulk_velocity(L, u[c], c);
    if (!L.masked() || immersed) {
      L.for_faces(c, false, [&](Index, Index, Index, Index q) {
        const auto fl = L.flag(c, q);
        if (fl == FaceFlag::active || L.solid_face(c, q)) u[c][q] += miss;
      });
      gradient_[c] += density * miss / dt;
      return;
    }
    refresh_response(grid, L, ghosts, projection, c, time);
    const double delta = miss / response_mean_;
    for (int a = 0; a < 3; ++a) L.for_active(a, [&](Index q) { u[a][q] += delta * response_[a][q]; });
    const double scale = delta * density / dt;
    L.for_cells([&](Index, Index, Index, Index q) {
      if (!L.is_solid(q)) p[q] += scale * psi_[q] - delta * corr * div_e_[q];
    });
    ghosts.pressure(p, false);
    gradient_[c] += density * delta / dt;
  }

  /// Mean of the controller's response <P e> over the fluid faces (1 without a mask); computed
  /// with the exact treatment's projection when the mask last changed.
  double response_mean() const { return response_mean_; }

  /// Restore the controller state (checkpoints).
  void restore_gradient(const Vec3& g) { gradient_ = g; }

 private:
  // w = P e and its potential for component c, for the current mask (one masked solve).
  void refresh_response(const MacGrid& grid, const FaceLayout& L, const GhostFiller& ghosts,
                        Projection& projection, int c, double time) {
    if (response_version_ == L.mask_version() && response_axis_ == c) return;
    for (auto& f : response_) f = grid.make_field();
    psi_ = grid.make_field();
    div_e_ = grid.make_field();
    L.for_active(c, [&](Index q) { response_[c][q] = 1.0; });
    for (int a = 0; a < 3; ++a) ghosts.velocity(a, response_[a], time, true);
    L.for_cells([&](Index, Index, Index, Index q) {
      if (!L.is_solid(q)) div_e_[q] = stencil::divergence(L, response_, q);
    });
    projection.solve_potential(L, ghosts, response_, psi_, time, false);
    for (int a = 0; a < 3; ++a) {
      const double ha = L.h(a);
      const Index sa = L.offset(a);
      L.for_active(a, [&](Index q) { response_[a][q] -= (psi_[q] - psi_[q - sa]) / ha; });
    }
    double sum = 0.0;
    Index count = 0;
    L.for_active(c, [&](Index q) {
      sum += response_[c][q];
      ++count;
    });
    response_mean_ = sum / static_cast<double>(count);
    if (!(response_mean_ > 0.0))
      throw ConvergenceError(
          "IncompressibleFlow: the flow-rate controller's response to a unit mean gradient is " +
          std::to_string(response_mean_) + " (the solid blocks the driven axis)");
    response_version_ = L.mask_version();
    response_axis_ = c;
  }

  PeriodicDrive drive_ = NoDrive{};
  Vec3 gradient_ = Vec3::Zero();
  VelocityField response_;  // w = P e = e - grad psi (e: 1 on the fluid faces of response_axis_)
  Field3<double> psi_, div_e_;
  double response_mean_ = 1.0;
  long response_version_ = -1;
  int response_axis_ = -1;
};

}  // namespace proppant::cfd
