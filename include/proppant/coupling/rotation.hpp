#pragma once
/// \file
/// Rotation variants of the fictitious-domain scheme, as tag types (STYLE: variants are tags,
/// not bools).
///   - WithoutRotation: the dissertation's (2.18), u_point = u_p; the fluid sends no torque
///     (CFDEM cfdemSolverIB before July 2012; the DEM still spins particles by contact torques);
///   - WithRotation: (2.12), u_point = u_p + omega x r, and the hydrodynamic torque is applied
///     (CFDEM from release 2012-07-12 in the imposition, `useTorque` from 2017-07-11).

#include <concepts>
#include <string_view>

namespace proppant::coupling {

struct WithoutRotation {
  static constexpr std::string_view name() { return "WithoutRotation"; }
  static constexpr bool rotates = false;  ///< omega x r imposed and torque applied?
};
struct WithRotation {
  static constexpr std::string_view name() { return "WithRotation"; }
  static constexpr bool rotates = true;
};

/// One of the two rotation tags.
template <class T>
concept RotationMode = std::same_as<T, WithoutRotation> || std::same_as<T, WithRotation>;

}  // namespace proppant::coupling
