#pragma once
/// \file
/// Drive control of a periodic box (periodic_drive.hpp): the driving gradient G = -d<p>/dx
/// [Pa/m] that enters the predictor as a uniform body force, and the flow-rate controller.
///
/// FlowRateControl: each step, before the projection, the uniform velocity correction
/// delta = U - <u> is added to the fluid unknowns of the driven component and the equivalent
/// gradient is accumulated, G += rho delta / dt, which converges to the steady driving gradient.
/// <u> is the mean over the component's fluid faces.

#include <string>
#include <utility>
#include <variant>

#include "proppant/cfd/face_layout.hpp"
#include "proppant/cfd/periodic_drive.hpp"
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
        require_finite("IncompressibleFlow", "MeanPressureGradient.gradient", g->gradient[a]);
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

  /// The controller's correction for a step of dt [s] (no-op without FlowRateControl).
  void apply_flow_rate_control(const FaceLayout& L, VelocityField& u, double dt, double density) {
    const auto* fr = flow_rate();
    if (fr == nullptr) return;
    const int c = fr->axis;
    const double delta = fr->bulk_velocity - bulk_velocity(L, u[c], c);
    L.for_active(c, [&](Index q) { u[c][q] += delta; });
    gradient_[c] += density * delta / dt;
  }

  /// Restore the controller state (checkpoints).
  void restore_gradient(const Vec3& g) { gradient_ = g; }

 private:
  PeriodicDrive drive_ = NoDrive{};
  Vec3 gradient_ = Vec3::Zero();
};

}  // namespace proppant::cfd
