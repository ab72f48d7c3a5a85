#pragma once
/// \file
/// Force and stress access for the coupling layer: the velocity gradient, strain rate and
/// viscous stress at any cell, and the hydrodynamic force and torque on a body, as an integral
/// over a set of cells (volume form) or over a closed surface.
///
///   grad u at a cell centre: d_b u_a = (u_a(+a) - u_a(-a)) / h_a on the diagonal (the two faces
///     of the cell), and for a != b the central difference across the cell of the average of its
///     two a-faces, (u_a(+b) - u_a(-b)) / (2 h_b) (ghosts and solid faces as stored: first order
///     next to a wall);
///   strain rate S = (grad u + grad u^T) / 2, viscous stress tau = 2 eta S (eta of the cell);
///   volume form (the fictitious-domain integral of (2.15)-(2.17)):
///     F_c = sum over c-faces f of w_f V [-(p_+ - p_-) / h_c + (div tau)_c(f)],  T = sum (x_f - x_0) x F_f,
///     w_f = (number of the face's two cells in the set) / 2, V the cell volume, p at time(), div tau the
///     momentum equation's own viscous operator (IncompressibleFlow::viscous_force_density); the
///     fields inside the set are the fluid's (a body whose velocity is imposed, not a masked solid:
///     the pressure inside masked solid cells is not computed);
///   surface form: F = sum_k w_k (-p n_k + tau n_k) over a quadrature of a closed surface (points,
///     outward normals, area weights), p and tau interpolated trilinearly from the cell centres,
///     T = sum_k w_k (x_k - x_0) x (-p n_k + tau n_k). sphere_surface() gives a Gauss-Legendre x
///     uniform quadrature of a sphere, exact for polynomials of degree < 2 n_polar on it;
///   wall shear stress on a wall face: the tangential traction eta du_t/dn the fluid exerts on the
///     wall, with the momentum equation's own wall flux du_t/dn = (u_1 - u_g) / h (u_1 the first
///     cell-centred tangential velocity, u_g its ghost, which holds the wall velocity): first
///     order in h for a general profile, but conservative, so that the wall stresses of a steady
///     driven channel balance the drive exactly (the discrete Poiseuille flow: G H / 2 to
///     round-off), eta of the first cell.
/// The force is what the fluid exerts on the body [N]; torque about x_0 [N m]. With a periodic
/// drive (MeanPressureGradient, FlowRateControl) the engine's p is the periodic part of the
/// pressure: the drive's gradient G adds G V_enclosed to a surface integral (a uniform
/// pressure -G x acting on the enclosed volume).

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd {

/// Force [N] and torque [N m] of the fluid on a body.
struct HydrodynamicLoad {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};

/// Velocity gradient G_ab = d u_a / d x_b [1/s] at cell (i, j, k).
template <class Flow>
Mat3 velocity_gradient(const Flow& flow, Index i, Index j, Index k) {
  const FaceLayout& L = flow.layout();
  const Index q = L.linear(i, j, k);
  Mat3 g = Mat3::Zero();
  for (int a = 0; a < 3; ++a) {
    const auto& ua = flow.velocity(a);
    const Index sa = L.offset(a);
    g(a, a) = (ua[q + sa] - ua[q]) / L.h(a);
    for (int b = 0; b < 3; ++b) {
      if (b == a || L.trivial(b)) continue;
      const Index sb = L.offset(b);
      g(a, b) = 0.25 * ((ua[q + sb] - ua[q - sb]) + (ua[q + sa + sb] - ua[q + sa - sb])) / L.h(b);
    }
  }
  return g;
}

/// Strain-rate tensor S = (grad u + grad u^T) / 2 [1/s] at cell (i, j, k).
template <class Flow>
Mat3 strain_rate(const Flow& flow, Index i, Index j, Index k) {
  const Mat3 g = velocity_gradient(flow, i, j, k);
  return 0.5 * (g + g.transpose());
}

/// Viscous stress tau = eta (grad u + grad u^T) [Pa] at cell (i, j, k), eta of that cell.
template <class Flow>
Mat3 viscous_stress(const Flow& flow, Index i, Index j, Index k) {
  return 2.0 * flow.cell_viscosity(i, j, k) * strain_rate(flow, i, j, k);
}

/// Tangential traction [Pa] the fluid exerts on the wall face `wall` under its boundary cell
/// (i, j, k) (the index along the wall's axis is ignored): eta du_t/dn for each tangential
/// component t (n into the fluid), the normal component 0 (the pressure is cell_pressure()).
template <class Flow>
Vec3 wall_shear_stress(const Flow& flow, Face wall, Index i, Index j, Index k) {
  const FaceLayout& L = flow.layout();
  const int a = face_axis(wall), side = face_side(wall);
  if (L.periodic(a))
    throw InvalidParameter(std::string("wall_shear_stress: face ") + face_name(wall) +
                           " is periodic, not a wall");
  std::array<Index, 3> idx{i, j, k};
  idx[a] = side == 0 ? 0 : L.n(a) - 1;
  for (int b = 0; b < 3; ++b)
    if (idx[b] < 0 || idx[b] >= L.n(b))
      throw_invalid("wall_shear_stress", std::string("cell index ") + "ijk"[b], static_cast<double>(idx[b]),
                    "[0, " + std::to_string(L.n(b) - 1) + "]");
  const Index q1 = L.linear(idx[0], idx[1], idx[2]);
  const Index qg = q1 - (side == 0 ? L.stride(a) : -L.stride(a));
  Vec3 t = Vec3::Zero();
  for (int b = 0; b < 3; ++b) {
    if (b == a) continue;
    const auto& ub = flow.velocity(b);
    const Index sb = L.offset(b);
    const double u1 = 0.5 * (ub[q1] + ub[q1 + sb]);
    const double ug = 0.5 * (ub[qg] + ub[qg + sb]);
    t[b] = flow.cell_viscosity(idx[0], idx[1], idx[2]) * (u1 - ug) / L.h(a);
  }
  return t;
}

/// Force and torque about `centre` on the cells where in_set(i, j, k) is true (volume form).
template <class Flow, class InSet>
HydrodynamicLoad load_on_cells(const Flow& flow, InSet&& in_set, const Vec3& centre) {
  const auto& grid = flow.grid();
  const FaceLayout& L = flow.layout();
  const double volume = grid.spacing(0) * grid.spacing(1) * grid.spacing(2);
  HydrodynamicLoad load;
  for (int c = 0; c < 3; ++c) {
    const Index sc = L.offset(c);
    L.for_faces(c, false, [&](Index i, Index j, Index k, Index q) {
      const std::array<Index, 3> hi{i, j, k};
      std::array<Index, 3> lo{i, j, k};
      lo[c] -= 1;  // the cell on the low side of the face
      const bool hi_in = hi[c] < L.n(c) && in_set(hi[0], hi[1], hi[2]);
      if (lo[c] < 0 && L.periodic(c)) lo[c] = L.n(c) - 1;
      const bool lo_in = lo[c] >= 0 && in_set(lo[0], lo[1], lo[2]);
      const double w = 0.5 * (static_cast<double>(hi_in) + static_cast<double>(lo_in));
      if (w == 0.0) return;
      const double dp = (flow.pressure_at_linear(q) - flow.pressure_at_linear(q - sc)) / L.h(c);
      Vec3 f = Vec3::Zero();
      f[c] = w * volume * (-dp + flow.viscous_force_density(c, q));
      load.force += f;
      load.torque += (grid.face_centre(c, i, j, k) - centre).cross(f);
    });
  }
  return load;
}

/// A quadrature of a closed surface: points [m], outward unit normals, area weights [m^2].
struct SurfaceQuadrature {
  std::vector<Vec3> points;
  std::vector<Vec3> normals;
  std::vector<double> weights;
};

/// Gauss-Legendre in cos(theta) (n_polar nodes) times 2 n_polar uniform azimuths on the sphere
/// of `radius` about `centre`: exact for polynomials of degree < 2 n_polar on the sphere.
inline SurfaceQuadrature sphere_surface(const Vec3& centre, double radius, int n_polar = 24) {
  require_positive("sphere_surface", "radius", radius);
  require_in_range("sphere_surface", "n_polar", n_polar, 1, 4096);
  // Gauss-Legendre nodes by Newton on P_n (Golub-Welsch would do as well).
  std::vector<double> x(static_cast<std::size_t>(n_polar)), w(static_cast<std::size_t>(n_polar));
  for (int m = 0; m < n_polar; ++m) {
    double z = std::cos(pi * (m + 0.75) / (n_polar + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int l = 2; l <= n_polar; ++l) {
        const double p2 = ((2.0 * l - 1.0) * z * p1 - (l - 1.0) * p0) / l;
        p0 = p1;
        p1 = p2;
      }
      dp = n_polar * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[static_cast<std::size_t>(m)] = z;
    w[static_cast<std::size_t>(m)] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
  SurfaceQuadrature s;
  const int n_az = 2 * n_polar;
  for (int m = 0; m < n_polar; ++m) {
    const double ct = x[static_cast<std::size_t>(m)], st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
    for (int l = 0; l < n_az; ++l) {
      const double phi = 2.0 * pi * (l + 0.5) / n_az;
      const Vec3 n(st * std::cos(phi), st * std::sin(phi), ct);
      s.points.push_back(centre + radius * n);
      s.normals.push_back(n);
      s.weights.push_back(radius * radius * w[static_cast<std::size_t>(m)] * 2.0 * pi / n_az);
    }
  }
  return s;
}

/// Trilinear interpolation of a cell-centred quantity value(i, j, k) at x [m]: periodic axes
/// wrap, other axes clamp to the first and last cell centres.
template <class Flow, class Value>
auto interpolate_cells(const Flow& flow, const Vec3& x, Value&& value) {
  const auto& grid = flow.grid();
  const FaceLayout& L = flow.layout();
  std::array<std::array<Index, 2>, 3> idx{};
  std::array<double, 3> frac{};
  for (int a = 0; a < 3; ++a) {
    const double s = (x[a] - grid.origin()[a]) / grid.spacing(a) - 0.5;
    const double fl = std::floor(s);
    Index i0 = static_cast<Index>(fl);
    double t = s - fl;
    Index i1 = i0 + 1;
    const Index n = L.n(a);
    if (L.periodic(a)) {
      i0 = ((i0 % n) + n) % n;
      i1 = ((i1 % n) + n) % n;
    } else {
      if (i0 < 0) i0 = 0, i1 = 0, t = 0.0;
      if (i1 > n - 1) i1 = n - 1, i0 = std::min(i0, n - 1);
    }
    idx[a] = {i0, i1};
    frac[a] = t;
  }
  using T = decltype(value(Index{0}, Index{0}, Index{0}));
  T sum = value(idx[0][0], idx[1][0], idx[2][0]) * 0.0;
  for (int c = 0; c < 8; ++c) {
    const int bi = c & 1, bj = (c >> 1) & 1, bk = (c >> 2) & 1;
    const double wgt =
        (bi ? frac[0] : 1.0 - frac[0]) * (bj ? frac[1] : 1.0 - frac[1]) * (bk ? frac[2] : 1.0 - frac[2]);
    if (wgt == 0.0) continue;
    sum += wgt * value(idx[0][bi], idx[1][bj], idx[2][bk]);
  }
  return sum;
}

/// Force and torque about `centre` from the traction -p n + tau n integrated over a closed surface.
template <class Flow>
HydrodynamicLoad load_on_surface(const Flow& flow, const SurfaceQuadrature& surface, const Vec3& centre) {
  HydrodynamicLoad load;
  for (std::size_t k = 0; k < surface.points.size(); ++k) {
    const Vec3& x = surface.points[k];
    const double p =
        interpolate_cells(flow, x, [&](Index i, Index j, Index kk) { return flow.cell_pressure(i, j, kk); });
    const Mat3 tau = interpolate_cells(
        flow, x, [&](Index i, Index j, Index kk) -> Mat3 { return viscous_stress(flow, i, j, kk); });
    const Vec3 t = surface.weights[k] * (-p * surface.normals[k] + tau * surface.normals[k]);
    load.force += t;
    load.torque += (x - centre).cross(t);
  }
  return load;
}

}  // namespace proppant::cfd
