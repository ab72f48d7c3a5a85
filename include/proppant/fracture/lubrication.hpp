#pragma once
/// \file
/// Lubrication flow of a power-law slurry between the fracture faces (5.7) on the mesh: a
/// finite-volume, 5-point discretisation on cell centres (PyFrac's finiteDiff_operator_laminar /
/// _power_law). Across the edge e between crack cells i and j the flux per unit edge length is
///   q_e = -K_e ((p_j - p_i) / h_e + rho_e g e_z . n_e),   K_e = (w_e^(2n+1) / M')^(1/n) |grad p|_e^(1/n -
///   1),
/// with w_e = (w_i + w_j)/2 and M' = 2^(n+1)(2n+1)^n/n^n k: the mean-velocity result of laminar
/// power-law slot flow (correlations/slot_flow.hpp, (3.1)/(3.7): q = W <u> with
/// -dp/dx = (k/B)((1/n+1) u_max/B)^n, u_max = (2n+1)/(n+1) <u>, B = W/2; the identity is checked
/// in tests/fracture/lubrication.test.cpp). n = 1 gives K_e = w_e^3 / (12 mu). |grad p|_e combines
/// the normal difference with the tangential gradient averaged from the two cells, and is bounded
/// below (K_e -> 0 would make n < 1 degenerate). No flux crosses the front: edges to cells outside
/// the crack carry none (tip cells hold the asymptotic volume). Gravity acts along -z (z up).
/// Per cell, (A p)_i + g_i = sum_e q_e(in) / (cell area / edge length) is the net inflow per
/// unit area; summed over the crack it vanishes exactly (each edge adds and removes the same q_e).
/// Units: w [m], p [Pa], K_e [m^3/(Pa s)] (n = 1), q_e [m^2/s].

#include <array>
#include <cmath>
#include <vector>

#include "proppant/core/types.hpp"
#include "proppant/fracture/mesh.hpp"
#include "proppant/fracture/properties.hpp"

namespace proppant::fracture {

/// The neighbouring pairs of a set of crack cells, in the local numbering of that set.
struct CrackEdges {
  std::vector<Index> a, b;           ///< local indices, b is the right (x) or top (z) neighbour of a
  std::vector<char> vertical;        ///< 1: z-edge (b above a), 0: x-edge (b right of a)
  std::vector<Index> cell_to_local;  ///< per mesh cell: local index or -1
  std::vector<std::array<Index, 4>> neighbours;  ///< per local cell: local left, right, bottom, top or -1

  Index size() const { return static_cast<Index>(a.size()); }

  CrackEdges(const Mesh& mesh, const std::vector<Index>& cells) {
    cell_to_local.assign(static_cast<std::size_t>(mesh.size()), -1);
    for (std::size_t k = 0; k < cells.size(); ++k)
      cell_to_local[static_cast<std::size_t>(cells[k])] = static_cast<Index>(k);
    neighbours.resize(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const auto nb = mesh.neighbours(cells[k]);
      for (int s = 0; s < 4; ++s)
        neighbours[k][static_cast<std::size_t>(s)] =
            nb[static_cast<std::size_t>(s)] < 0
                ? -1
                : cell_to_local[static_cast<std::size_t>(nb[static_cast<std::size_t>(s)])];
    }
    for (std::size_t k = 0; k < cells.size(); ++k) {
      for (int side : {Mesh::right, Mesh::top}) {
        const Index nb = mesh.neighbour(cells[k], side);
        if (nb < 0 || cell_to_local[static_cast<std::size_t>(nb)] < 0) continue;
        a.push_back(static_cast<Index>(k));
        b.push_back(cell_to_local[static_cast<std::size_t>(nb)]);
        vertical.push_back(side == Mesh::top ? 1 : 0);
      }
    }
  }
};

/// Power-law slot conductivity and the edge operator built from it.
class Lubrication {
 public:
  explicit Lubrication(const Fluid& fluid, double gravity = 0.0)
      : Mp_(fluid.scaled_consistency()), n_(fluid.flow_index), g_(gravity) {}

  double flow_index() const { return n_; }
  double scaled_consistency() const { return Mp_; }
  double gravity() const { return g_; }

  /// K(w, |grad p|) [m^(2+1/n) / (Pa^(1/n) s)]; |grad p| is bounded below by min_gradient.
  double conductivity(double w, double grad) const {
    if (w <= 0.0) return 0.0;
    if (n_ == 1.0) return w * w * w / Mp_;
    const double g = std::max(std::abs(grad), min_gradient);
    return std::pow(std::pow(w, 2.0 * n_ + 1.0) / Mp_, 1.0 / n_) * std::pow(g, 1.0 / n_ - 1.0);
  }

  /// Edge conductivities for widths w and pressures p on the local cells (p is used only for n != 1).
  /// rho: per local cell slurry density for the gravity term (empty: none). ratio: per local cell
  /// slurry consistency relative to the fluid's, k(c)/k_f (empty: 1); an edge takes the mean r_e
  /// of its two cells and K_e = (w_e^(2n+1) / (M' r_e))^(1/n) |grad p|^(1/n - 1).
  std::vector<double> edge_conductivities(const Mesh& mesh, const CrackEdges& e, const VecX& w, const VecX& p,
                                          const VecX& rho, const VecX& ratio = VecX()) const {
    std::vector<double> K(static_cast<std::size_t>(e.size()));
    const double hx = mesh.hx(), hz = mesh.hz();
    for (Index k = 0; k < e.size(); ++k) {
      const Index i = e.a[static_cast<std::size_t>(k)], j = e.b[static_cast<std::size_t>(k)];
      const double we = 0.5 * (w[i] + w[j]);
      double grad = 0.0;
      if (n_ != 1.0) {
        const bool vert = e.vertical[static_cast<std::size_t>(k)];
        const double h = vert ? hz : hx;
        double gn = (p[j] - p[i]) / h;
        if (vert && rho.size() > 0) gn += 0.5 * (rho[i] + rho[j]) * g_;
        const double gt = 0.5 * (tangential(mesh, e, p, i, vert) + tangential(mesh, e, p, j, vert));
        grad = std::hypot(gn, gt);
      }
      K[static_cast<std::size_t>(k)] = conductivity(we, grad);
      if (ratio.size() > 0) {
        const double re = 0.5 * (ratio[i] + ratio[j]);
        K[static_cast<std::size_t>(k)] /= n_ == 1.0 ? re : std::pow(re, 1.0 / n_);
      }
    }
    return K;
  }

  /// Net inflow per unit area (A p + g)_i of every local cell.
  void net_inflow(const Mesh& mesh, const CrackEdges& e, const std::vector<double>& K, const VecX& p,
                  const VecX& rho, VecX& out, bool with_gravity = true) const {
    out.setZero(p.size());
    const double hx = mesh.hx(), hz = mesh.hz();
    for (Index k = 0; k < e.size(); ++k) {
      const Index i = e.a[static_cast<std::size_t>(k)], j = e.b[static_cast<std::size_t>(k)];
      const bool vert = e.vertical[static_cast<std::size_t>(k)];
      const double h = vert ? hz : hx;
      double drive = (p[j] - p[i]) / h;
      if (with_gravity && vert && rho.size() > 0) drive += 0.5 * (rho[i] + rho[j]) * g_;
      const double q = -K[static_cast<std::size_t>(k)] * drive;  // from i to j, per unit edge length
      out[i] -= q / h;
      out[j] += q / h;
    }
  }

  /// Flux per unit edge length from a to b on every edge [m^2/s].
  std::vector<double> edge_fluxes(const Mesh& mesh, const CrackEdges& e, const std::vector<double>& K,
                                  const VecX& p, const VecX& rho) const {
    std::vector<double> q(static_cast<std::size_t>(e.size()));
    for (Index k = 0; k < e.size(); ++k) {
      const Index i = e.a[static_cast<std::size_t>(k)], j = e.b[static_cast<std::size_t>(k)];
      const bool vert = e.vertical[static_cast<std::size_t>(k)];
      double drive = (p[j] - p[i]) / (vert ? mesh.hz() : mesh.hx());
      if (vert && rho.size() > 0) drive += 0.5 * (rho[i] + rho[j]) * g_;
      q[static_cast<std::size_t>(k)] = -K[static_cast<std::size_t>(k)] * drive;
    }
    return q;
  }

  /// The operator A of net_inflow as a sparse matrix on the local cells (gravity excluded).
  SparseMat matrix(const Mesh& mesh, const CrackEdges& e, const std::vector<double>& K, Index n) const {
    std::vector<Triplet> t;
    t.reserve(static_cast<std::size_t>(4 * e.size()));
    for (Index k = 0; k < e.size(); ++k) {
      const Index i = e.a[static_cast<std::size_t>(k)], j = e.b[static_cast<std::size_t>(k)];
      const double h = e.vertical[static_cast<std::size_t>(k)] ? mesh.hz() : mesh.hx();
      const double c = K[static_cast<std::size_t>(k)] / (h * h);
      t.emplace_back(i, i, -c);
      t.emplace_back(i, j, c);
      t.emplace_back(j, j, -c);
      t.emplace_back(j, i, c);
    }
    SparseMat A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
  }

  static constexpr double min_gradient = 1e-6;  ///< lower bound of |grad p| for n != 1 [Pa/m]

 private:
  // Tangential pressure gradient of local cell i along the edge direction (x for a z-edge, z for
  // an x-edge): central where both neighbours are in the crack, one-sided where one is.
  static double tangential(const Mesh& mesh, const CrackEdges& e, const VecX& p, Index i,
                           bool vertical_edge) {
    const auto& nb = e.neighbours[static_cast<std::size_t>(i)];
    const Index lo = vertical_edge ? nb[0] : nb[2], hi = vertical_edge ? nb[1] : nb[3];
    const double h = vertical_edge ? mesh.hx() : mesh.hz();
    if (lo >= 0 && hi >= 0) return (p[hi] - p[lo]) / (2.0 * h);
    if (hi >= 0) return (p[hi] - p[i]) / h;
    if (lo >= 0) return (p[i] - p[lo]) / h;
    return 0.0;
  }

  double Mp_, n_, g_;
};

}  // namespace proppant::fracture
