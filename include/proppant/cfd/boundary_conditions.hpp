#pragma once
/// \file
/// Box-face boundary conditions of the flow engine: the conditions of the dissertation's
/// sections 3.2.2, 3.4.2, 3.3.2 (porous walls), 4.2.1 and 6.2.1, one per box face.
///
/// | condition        | normal velocity      | tangential velocity | pressure   | source              |
/// |------------------|----------------------|---------------------|------------|---------------------|
/// | Periodic         | periodic             | periodic            | periodic   | 3.2.2 (top/bottom)  |
/// | NoSlipWall       | 0                    | 0                   | dp/dn = 0  | (3.3), (4.7)        |
/// | MovingWall       | 0                    | wall velocity       | dp/dn = 0  | lid-driven cavity   |
/// | Inflow           | prescribed u(x, t)   | prescribed          | dp/dn = 0  | (3.1)/(6.1), (3.11) |
/// | Outflow          | du/dn = 0            | du/dn = 0           | p = 0      | (3.4)               |
/// | PorousWall       | leak a, leaving      | 0                   | dp/dn = 0  | (3.9)               |
/// | ConstantPressure | du/dn = 0            | du/dn = 0           | p = value  | (4.8)               |
/// | VelocityOutlet   | prescribed u_n(x, t) | du/dn = 0           | dp/dn = 0  | 6.2.1 (outlet 1)    |
///
/// VelocityOutlet is an outlet whose flux is fixed (the flow split of the branched slot, 6.2.1:
/// outlet 1 carries exactly (1 - beta) of the inflow) but whose tangential velocity leaves with
/// the flow: a disturbance convected to it (a particle wake) passes through, where an Inflow
/// face (u_t = 0 by mirror ghosts) reflects it.
///
/// Discrepancies: (4.7) and (4.8) print d/dx for faces normal to y and z; the intended derivative
/// is the face-normal one, d/dn, which is what is implemented. (3.9) prints u_y|y=0 = -a and
/// u_y|y=W = +a, i.e. a > 0 leaves through both walls; PorousWall::leak_velocity follows that sign.
/// Units: m/s, Pa.

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <variant>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// Faces of the box, indexed 2 * axis + side (side 0 = low, 1 = high).
enum class Face { x_low = 0, x_high = 1, y_low = 2, y_high = 3, z_low = 4, z_high = 5 };

inline constexpr int face_axis(Face f) { return static_cast<int>(f) / 2; }
inline constexpr int face_side(Face f) { return static_cast<int>(f) % 2; }
inline constexpr Face make_face(int axis, int side) { return static_cast<Face>(2 * axis + side); }
inline const char* face_name(Face f) {
  static constexpr const char* names[6] = {"x_low", "x_high", "y_low", "y_high", "z_low", "z_high"};
  return names[static_cast<int>(f)];
}

/// Periodic face; its partner on the same axis must be periodic too.
struct Periodic {};
/// Stationary no-slip wall: u = 0.
struct NoSlipWall {};
/// Wall moving in its own plane with `velocity` [m/s] (the normal component must be 0).
struct MovingWall {
  Vec3 velocity = Vec3::Zero();  ///< wall velocity [m/s]
};
/// Prescribed velocity u(x, t) [m/s] on the face (inflow profile).
struct Inflow {
  std::function<Vec3(const Vec3& position, double time)> velocity;  ///< [m/s] at face point [m], time [s]
};
/// Zero-gradient velocity with p = 0 (outlet).
struct Outflow {};
/// Porous wall: no slip along the wall, normal velocity `leak_velocity` leaving the domain (3.9).
struct PorousWall {
  double leak_velocity = 0.0;  ///< a [m/s], > 0 leaves the domain
};
/// Outlet with a prescribed normal velocity and zero-gradient (Neumann) tangential velocity:
/// the flux through the face is exactly that of the velocity function, and what the flow carries
/// along the face (a wake, a vortex) leaves instead of being reflected.
struct VelocityOutlet {
  /// [m/s] at face point [m], time [s]; only the face-normal component is used
  std::function<Vec3(const Vec3& position, double time)> velocity;
};
/// Open face at constant pressure with zero-gradient velocity (4.8).
struct ConstantPressure {
  double pressure = 0.0;  ///< p on the face [Pa]
};

// New kinds go at the end: checkpoint digests hash the variant index (detail/flow_checkpoint.hpp).
using FaceCondition = std::variant<Periodic, NoSlipWall, MovingWall, Inflow, Outflow, PorousWall,
                                   ConstantPressure, VelocityOutlet>;

/// How the pressure (and the projection potential) behaves at a face.
enum class PressureCondition { periodic, neumann, dirichlet };

/// The six face conditions of the box.
class BoxBoundary {
 public:
  /// Every face periodic.
  BoxBoundary() { faces_.fill(Periodic{}); }

  BoxBoundary& set(Face f, FaceCondition c) {
    faces_[static_cast<std::size_t>(f)] = std::move(c);
    return *this;
  }
  /// Same condition on both faces normal to `axis`.
  BoxBoundary& set_axis(int axis, const FaceCondition& c) {
    set(make_face(axis, 0), c);
    return set(make_face(axis, 1), c);
  }
  const FaceCondition& operator[](Face f) const { return faces_[static_cast<std::size_t>(f)]; }
  const FaceCondition& at(int axis, int side) const {
    return faces_[static_cast<std::size_t>(2 * axis + side)];
  }

  bool periodic(int axis) const { return std::holds_alternative<Periodic>(at(axis, 0)); }

  PressureCondition pressure_condition(int axis, int side) const {
    const auto& c = at(axis, side);
    if (std::holds_alternative<Periodic>(c)) return PressureCondition::periodic;
    if (std::holds_alternative<Outflow>(c) || std::holds_alternative<ConstantPressure>(c))
      return PressureCondition::dirichlet;
    return PressureCondition::neumann;
  }

  /// Whether face (a, s) keeps a zero-gradient tangential velocity (Outflow, ConstantPressure,
  /// VelocityOutlet).
  bool zero_gradient_tangential(int axis, int side) const {
    return pressure_condition(axis, side) == PressureCondition::dirichlet ||
           std::holds_alternative<VelocityOutlet>(at(axis, side));
  }

  /// Throws InvalidParameter when a periodic face lacks its partner, a moving wall moves through
  /// itself, an inflow or velocity outlet has no velocity function or a value is not finite.
  void validate() const {
    for (int a = 0; a < 3; ++a) {
      const bool p0 = std::holds_alternative<Periodic>(at(a, 0));
      const bool p1 = std::holds_alternative<Periodic>(at(a, 1));
      if (p0 != p1) {
        const Face lone = p0 ? make_face(a, 0) : make_face(a, 1);
        throw InvalidParameter(std::string("BoxBoundary: face ") + face_name(lone) +
                               " is periodic but its partner face is not; periodic faces come in pairs");
      }
      for (int s = 0; s < 2; ++s) {
        const Face f = make_face(a, s);
        const auto& c = at(a, s);
        if (const auto* m = std::get_if<MovingWall>(&c)) {
          for (int d = 0; d < 3; ++d)
            require_finite("BoxBoundary", "MovingWall.velocity[" + std::to_string(d) + "]", m->velocity[d]);
          if (m->velocity[a] != 0.0)
            throw_invalid("BoxBoundary",
                          "MovingWall.velocity[" + std::to_string(a) + "] (normal component, face " +
                              face_name(f) + ")",
                          m->velocity[a], "[0, 0] (a wall moves in its own plane)");
        } else if (const auto* in = std::get_if<Inflow>(&c)) {
          if (!in->velocity)
            throw InvalidParameter(std::string("BoxBoundary: Inflow on face ") + face_name(f) +
                                   " has no velocity function");
        } else if (const auto* vo = std::get_if<VelocityOutlet>(&c)) {
          if (!vo->velocity)
            throw InvalidParameter(std::string("BoxBoundary: VelocityOutlet on face ") + face_name(f) +
                                   " has no velocity function");
        } else if (const auto* pw = std::get_if<PorousWall>(&c)) {
          require_finite("BoxBoundary", "PorousWall.leak_velocity", pw->leak_velocity);
        } else if (const auto* cp = std::get_if<ConstantPressure>(&c)) {
          require_finite("BoxBoundary", "ConstantPressure.pressure", cp->pressure);
        }
      }
    }
  }

 private:
  std::array<FaceCondition, 6> faces_;
};

}  // namespace proppant::cfd
