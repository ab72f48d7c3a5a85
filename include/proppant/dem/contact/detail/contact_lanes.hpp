#pragma once
/// \file
/// Internal: the contact kinematics of eq. (2.10) written once over a lane type
/// (proppant/dem/detail/lanes.hpp), for sphere-sphere pairs and sphere-wall contacts alike.
/// Include proppant/dem/simulation.hpp instead.
///
/// Convention (proppant/dem/contact/contact_law.hpp): n from body j (or the wall) to body i,
/// v_n = (v_i - v_j).n, and the slip of the contact points
///   v_t = v_c - (v_c.n) n,   v_c = v_i - v_j - (l_i w_i + l_j w_j) x n,
/// with lever arms l = the full radii (LAMMPS gran/*/history, rigid-body theory); a wall has
/// no spin.

#include "proppant/dem/detail/lanes.hpp"

namespace proppant::dem::detail {

/// Kinematics of one contact per lane, as the contact laws read them.
template <class L>
struct ContactLanes {
  L nx, ny, nz;       ///< unit normal from j to i [-]
  L overlap;          ///< delta [m]
  L normal_velocity;  ///< (v_i - v_j).n [m/s]
  L tx, ty, tz;       ///< tangential slip of the contact points [m/s]
};

/// Normal and overlap of a sphere pair from the separation d = x_i - x_j (image shift included)
/// and the radius sum: n = d/|d|, delta = r_i + r_j - |d|.
template <class L>
inline void pair_normal(L dx, L dy, L dz, L radius_sum, ContactLanes<L>& c) {
  const L d2 = dx * dx + dy * dy + dz * dz;
  const L dist = lane_sqrt(d2);
  const L inv_dist = 1.0 / dist;
  c.nx = dx * inv_dist;
  c.ny = dy * inv_dist;
  c.nz = dz * inv_dist;
  c.overlap = radius_sum - dist;
}

/// Normal velocity and tangential slip from the normal in c, the relative velocity
/// vr = v_i - v_j and the lever-weighted spin sum w = l_i w_i + l_j w_j.
template <class L>
inline void slip_kinematics(L vrx, L vry, L vrz, L wx, L wy, L wz, ContactLanes<L>& c) {
  const L nx = c.nx, ny = c.ny, nz = c.nz;
  c.normal_velocity = vrx * nx + vry * ny + vrz * nz;
  const L vcx = vrx - (wy * nz - wz * ny), vcy = vry - (wz * nx - wx * nz), vcz = vrz - (wx * ny - wy * nx);
  const L vcn = vcx * nx + vcy * ny + vcz * nz;
  c.tx = vcx - vcn * nx;
  c.ty = vcy - vcn * ny;
  c.tz = vcz - vcn * nz;
}

}  // namespace proppant::dem::detail
