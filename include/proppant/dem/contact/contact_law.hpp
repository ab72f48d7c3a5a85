#pragma once
/// \file
/// The `ContactLaw` role: a policy that turns the kinematics of one contact (overlap, normal,
/// relative velocity of the contact points, effective radius and mass) and the contact's
/// tangential history into the force on the first body of the pair.
///
/// Convention (LIGGGHTS/LAMMPS): the unit normal n points from body j (or the wall) to body i;
/// normal_velocity = (v_i - v_j) . n is negative while the bodies approach; tangential_velocity
/// is the tangential part of the relative velocity of the contact points including the spin
/// terms; the returned force acts on i (j receives its negative). Units: SI.

#include <concepts>
#include <string_view>

#include "proppant/core/types.hpp"
#include "proppant/dem/material.hpp"

namespace proppant::dem {

/// Kinematics of one contact, filled by the engine for the contact law.
struct ContactKinematics {
  Vec3 normal = Vec3::UnitZ();              ///< unit normal from j to i [-]
  double overlap = 0;                       ///< overlap delta > 0 [m]
  double normal_velocity = 0;               ///< (v_i - v_j).n, < 0 approaching [m/s]
  Vec3 tangential_velocity = Vec3::Zero();  ///< tangential slip velocity of contact points [m/s]
  double effective_radius = 0;              ///< R* [m]
  double effective_mass = 0;                ///< m* [kg]
};

/// What the normal force may do at the end of a damped contact.
enum class NormalForce {
  allow_tensile,  ///< F_n = k_n delta - gamma_n v_n may become slightly negative (LIGGGHTS default)
  clamp_at_zero   ///< F_n = max(0, ...) (LIGGGHTS `limitForce on`)
};

/// Lever arm l of a contact: the contact point sits at l n from the centre for the slip
/// velocity (v_i - v_j - (l_i w_i + l_j w_j) x n) and the torques (l n x F).
enum class ContactLever {
  full_radius,  ///< l = r (LAMMPS gran/*/history; the rigid-body theory of Chung & Ooi): default
  liggghts      ///< l = r - delta/2 for pairs and walls (LIGGGHTS 3.x; measured: impact_peer.py)
};

/// How the tangential force is limited by Coulomb friction, mu |F_n|.
enum class CoulombLimit {
  /// LIGGGHTS 3.x `tangential_model_history.h` (the dissertation's engine): the spring force
  /// k_t |xi| is capped at mu |F_n| and the history reset to match (xi = -F_t/k_t); the damper
  /// is added only while the spring is below the cap, so |F_t| may exceed mu |F_n| by the damping.
  liggghts,
  /// The criterion of LAMMPS `pair gran/hooke/history` and `gran/hertz/history`: spring plus
  /// damper are capped together at mu |F_n|; the history is then reset to -F_t/k_t as LIGGGHTS
  /// resets it (this engine's law before issue 10). LAMMPS' own reset,
  /// xi = (mu|F_n|/|F|)(xi + gamma_t v_t/k_t) - gamma_t v_t/k_t, stores the damper in the spring;
  /// with a Hertzian k_t that grows during loading this reversed the tangential force early in
  /// Chung & Ooi test 6 and gave 0.88 mu J_n (measured), so it is not offered.
  lammps_criterion
};

/// The runtime parameters of the Hertzian laws (HertzMindlin, HertzMindlinDeresiewicz).
struct HertzParams {
  /// Whether the damped normal force may become tensile at the end of contact.
  NormalForce normal_force = NormalForce::allow_tensile;
  /// How friction limits the tangential force (LIGGGHTS' cap on the spring by default).
  CoulombLimit coulomb_limit = CoulombLimit::liggghts;
};

/// A contact law: a named policy with a Params aggregate whose const force() advances the
/// contact's tangential history by one step of length dt and returns the force on body i.
/// The engine calls it with dt = 0 in its set-up evaluation (Simulation::initialise): forces
/// without a history increment, as LAMMPS/LIGGGHTS do in `setup()` (shearupdate = 0).
template <class L>
concept ContactLaw = requires(const L law, const PairMaterial& pair, const ContactKinematics& k,
                              Vec3& tangential_history, double dt) {
  // A readable name for logs, benchmark labels and error messages.
  { L::name() } -> std::convertible_to<std::string_view>;
  // Runtime parameters live in one documented aggregate, validated at construction.
  typename L::Params;
  requires std::constructible_from<L, typename L::Params>;
  // The kernel: force on body i, history updated in place.
  { law.force(pair, k, tangential_history, dt) } -> std::same_as<Vec3>;
};

}  // namespace proppant::dem
