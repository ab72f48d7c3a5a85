#pragma once
/// \file
/// Remote (in-situ) stress of section 7.2.3 and the traction boundary conditions (7.6).
///
/// In-situ stresses are given compression-positive, as in the dissertation: sigma_hmin acts
/// along global Y (normal to the hydraulic fracture), sigma_Hmax along X (the fracture's strike)
/// and sigma_v along Z. Inside the library stresses are tension-positive, so the remote tensor
/// is S = -diag(sigma_Hmax, sigma_hmin, sigma_v). Units: [Pa].
///
/// Boundary conditions (7.6) for an open, fluid-filled element with pressure p: the total
/// traction (remote + induced) is -p n. The induced traction that the DDs must produce is then
///   normal:  t3 = -(p - sigma_n,remote)       (sigma_n,remote compression-positive)
///   shear:   t1 = -tau1,remote, t2 = -tau2,remote          (TotalShearTractionFree, default)
/// The printed (7.6) sets the induced shear to zero (sigma_13 = sigma_23 = 0), which is right
/// only when the element is a principal plane of the remote stress: for a natural fracture at
/// theta != 90 deg with sigma_Hmax != sigma_hmin it leaves the remote shear on a fluid-filled
/// face. That literal form is the tag InducedShearZero (to reproduce the dissertation).

#include <cmath>
#include <concepts>
#include <string>
#include <string_view>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/rectangular_element.hpp"

namespace proppant::ddm {

/// Principal in-situ stresses along X, Y, Z, compression positive [Pa] (RemoteStressTensor
/// below for any other orientation).
struct RemoteStress {
  double sigma_hmin = 1.379e7;  ///< minimum horizontal stress, along Y [Pa] (compression > 0)
  double sigma_Hmax = 1.379e7;  ///< maximum horizontal stress, along X [Pa]
  double sigma_v = 2.0e7;       ///< vertical stress, along Z [Pa]

  /// Validate (finite, non-negative) and return the tension-positive global tensor.
  Mat3 tensor() const {
    require_non_negative("RemoteStress", "sigma_hmin", sigma_hmin);
    require_non_negative("RemoteStress", "sigma_Hmax", sigma_Hmax);
    require_non_negative("RemoteStress", "sigma_v", sigma_v);
    Mat3 s = Mat3::Zero();
    s(0, 0) = -sigma_Hmax;
    s(1, 1) = -sigma_hmin;
    s(2, 2) = -sigma_v;
    return s;
  }
};

/// A general remote stress: any symmetric tensor, compression positive, in the global frame
/// (principal axes need not be X, Y, Z). `from_principal` builds one from three principal
/// values and their directions. Units: [Pa].
struct RemoteStressTensor {
  Mat3 compression = Mat3::Zero();  ///< sigma_ij, compression positive [Pa], symmetric

  /// Principal values s1, s2, s3 (compression positive) along the columns of `axes`
  /// (orthonormal, right- or left-handed).
  static RemoteStressTensor from_principal(double s1, double s2, double s3, const Mat3& axes) {
    require_finite("RemoteStressTensor", "s1", s1);
    require_finite("RemoteStressTensor", "s2", s2);
    require_finite("RemoteStressTensor", "s3", s3);
    const double orth = (axes.transpose() * axes - Mat3::Identity()).cwiseAbs().maxCoeff();
    if (!(orth <= 1e-10)) throw_invalid("RemoteStressTensor", "max |axes^T axes - I|", orth, "[0, 1e-10]");
    RemoteStressTensor t;
    t.compression = axes * Vec3(s1, s2, s3).asDiagonal() * axes.transpose();
    return t;
  }
  /// The axis-aligned RemoteStress rotated by `azimuth_deg` about Z (sigma_Hmax at that angle
  /// from X towards Y).
  static RemoteStressTensor rotated(const RemoteStress& r, double azimuth_deg) {
    require_finite("RemoteStressTensor", "azimuth_deg", azimuth_deg);
    const double a = azimuth_deg * pi / 180;
    Mat3 axes;
    axes << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    (void)r.tensor();  // validates
    return from_principal(r.sigma_Hmax, r.sigma_hmin, r.sigma_v, axes);
  }

  /// Validate (finite, symmetric to 1e-12 relative) and return the tension-positive tensor.
  Mat3 tensor() const {
    for (Index i = 0; i < 3; ++i)
      for (Index j = 0; j < 3; ++j) require_finite("RemoteStressTensor", "compression", compression(i, j));
    const double scale = std::max(compression.cwiseAbs().maxCoeff(), 1e-300);
    const double asym = (compression - compression.transpose()).cwiseAbs().maxCoeff() / scale;
    if (!(asym <= 1e-12))
      throw_invalid("RemoteStressTensor", "asymmetry |s - s^T| / max|s|", asym, "[0, 1e-12]");
    return -compression;
  }
};

/// A remote stress: anything that gives the tension-positive global tensor.
template <class R>
concept RemoteStressField = requires(const R& r) {
  { r.tensor() } -> std::convertible_to<Mat3>;  // the one thing the boundary condition needs
};

/// Tag: the total shear traction on a fluid-filled element vanishes (mechanically correct).
struct TotalShearTractionFree {
  static constexpr std::string_view name() { return "total shear traction free"; }
  static constexpr bool cancels_remote_shear = true;
};
/// Tag: the induced shear traction vanishes, as printed in (7.6).
struct InducedShearZero {
  static constexpr std::string_view name() { return "induced shear zero (7.6 as printed)"; }
  static constexpr bool cancels_remote_shear = false;
};

/// Right-hand side sigma_boundary of (7.7): induced tractions (t1, t2, t3) per element for the
/// fluid pressures `pressure` [Pa] (one per element) under `remote`.
template <class ShearCondition = TotalShearTractionFree, RemoteStressField Remote = RemoteStress>
VecX traction_boundary_condition(const std::vector<RectangularElement>& elements,
                                 const std::vector<double>& pressure, const Remote& remote,
                                 ShearCondition = {}) {
  if (pressure.size() != elements.size()) {
    throw InvalidParameter("traction_boundary_condition: pressure has " + std::to_string(pressure.size()) +
                           " values for " + std::to_string(elements.size()) + " elements");
  }
  const Mat3 S = remote.tensor();
  VecX rhs(3 * static_cast<Index>(elements.size()));
  for (std::size_t i = 0; i < elements.size(); ++i) {
    require_finite("traction_boundary_condition", "pressure", pressure[i]);
    const Mat3& E = elements[i].frame();
    const Vec3 t_remote = E.transpose() * (S * E.col(2));  // remote traction in the element frame
    const Index r = 3 * static_cast<Index>(i);
    rhs[r + 2] = -pressure[i] - t_remote[2];
    if constexpr (ShearCondition::cancels_remote_shear) {
      rhs[r + 0] = -t_remote[0];
      rhs[r + 1] = -t_remote[1];
    } else {
      rhs[r + 0] = 0.0;
      rhs[r + 1] = 0.0;
    }
  }
  return rhs;
}

}  // namespace proppant::ddm
