#pragma once
/// \file
/// Eddy viscosity on the three edge families for the k-epsilon closure (k_epsilon.hpp): the
/// mean of an edge's fluid cells, the wall viscosity nu_t,w (wall_functions.hpp) on edges lying
/// on a wall (a box wall face or the face of a solid cell), the mean of the fluid cells on
/// edges lying on an open box face (Inflow, Outflow, ConstantPressure, VelocityOutlet), across which the flow
/// continues. Edge family p holds the edges parallel to axis p (the engine's layout,
/// viscosity_field.hpp). Units: eta [Pa s].

#include <array>
#include <variant>

#include "proppant/cfd/boundary_conditions.hpp"
#include "proppant/cfd/face_layout.hpp"
#include "proppant/core/field.hpp"

namespace proppant::cfd::detail {

// Edge values: mean of the fluid cells, the wall viscosity on edges lying on a wall. An edge
// on an open box face (Inflow, Outflow, ConstantPressure, VelocityOutlet) takes the mean of its fluid cells:
// the flow continues across it.
inline void edge_eddy_viscosity(const FaceLayout& L, const BoxBoundary& bc, const Field3<double>& cell,
                                const std::array<Field3<double>, 3>& wall,
                                std::array<Field3<double>, 3>& edge) {
  auto open_face = [&](int axis, int side) {
    return std::holds_alternative<Inflow>(bc.at(axis, side)) || L.zero_gradient_tangential(axis, side);
  };
  const std::array<Index, 3> n{L.n(0), L.n(1), L.n(2)};
  auto wrap_index = [&](int axis, Index i, bool& inside) {
    if (L.periodic(axis)) {
      inside = true;
      return (i % n[axis] + n[axis]) % n[axis];
    }
    inside = i >= 0 && i < n[axis];
    return i;
  };
  for (int p = 0; p < 3; ++p) {
    const int a = p == 0 ? 1 : 0;
    const int b = p == 2 ? 1 : 2;
    std::array<Index, 3> hi{n[0], n[1], n[2]};
    hi[a] += L.trivial(a) ? 0 : 1;
    hi[b] += L.trivial(b) ? 0 : 1;
    Field3<double>& out = edge[p];
    for (Index kk = 0; kk < hi[2]; ++kk)
      for (Index j = 0; j < hi[1]; ++j)
        for (Index i = 0; i < hi[0]; ++i) {
          const std::array<Index, 3> idx{i, j, kk};
          // Cells (da, db) in {0, 1}^2: index idx - 1 + d along a and b.
          std::array<Index, 4> cq{};
          std::array<bool, 4> fl{};
          bool across_open = false;
          for (int da = 0; da < 2; ++da)
            for (int db = 0; db < 2; ++db) {
              std::array<Index, 3> c = idx;
              bool ina = true, inb = true;
              c[a] = wrap_index(a, idx[a] - 1 + da, ina);
              c[b] = wrap_index(b, idx[b] - 1 + db, inb);
              const int m = 2 * da + db;
              if (ina && inb) {
                cq[m] = L.linear(c[0], c[1], c[2]);
                fl[m] = !L.is_solid(cq[m]);
              } else {
                fl[m] = false;
                if (!ina) across_open = across_open || open_face(a, c[a] < 0 ? 0 : 1);
                if (!inb) across_open = across_open || open_face(b, c[b] < 0 ? 0 : 1);
              }
            }
          double v = 0.0;
          // m = 2 da + db: the pairs (0,2) and (1,3) differ in a, (0,1) and (2,3) in b.
          if (across_open) {
            int count = 0;
            for (int m = 0; m < 4; ++m)
              if (fl[m]) {
                v += cell[cq[m]];
                ++count;
              }
            v = count > 0 ? v / count : 0.0;
          } else if (fl[0] && fl[1] && fl[2] && fl[3]) {
            v = 0.25 * (cell[cq[0]] + cell[cq[1]] + cell[cq[2]] + cell[cq[3]]);
          } else if (fl[1] && fl[3] && !fl[0] && !fl[2]) {  // wall normal to b below (db = 0 missing)
            v = 0.5 * (wall[b][cq[1]] + wall[b][cq[3]]);
          } else if (fl[0] && fl[2] && !fl[1] && !fl[3]) {  // wall normal to b above
            v = 0.5 * (wall[b][cq[0]] + wall[b][cq[2]]);
          } else if (fl[2] && fl[3] && !fl[0] && !fl[1]) {  // wall normal to a below
            v = 0.5 * (wall[a][cq[2]] + wall[a][cq[3]]);
          } else if (fl[0] && fl[1] && !fl[2] && !fl[3]) {  // wall normal to a above
            v = 0.5 * (wall[a][cq[0]] + wall[a][cq[1]]);
          } else {
            int count = 0;
            for (int m = 0; m < 4; ++m)
              if (fl[m]) {
                v += cell[cq[m]];
                ++count;
              }
            v = count > 0 ? v / count : 0.0;
          }
          out[L.linear(i, j, kk)] = v;
        }
  }
}

}  // namespace proppant::cfd::detail
