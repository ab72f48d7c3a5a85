#pragma once
/// \file
/// Internal to proppant/fracture/proppant/transport.hpp (include that instead): the directed
/// proppant transfers of one explicit sub-step and the cut that keeps every cell within its room.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "proppant/core/types.hpp"

namespace proppant::fracture::detail {

/// Proppant volume [m^3] moved in one sub-step from cell `from` (-1: a source) to cell `to`.
struct Transfer {
  Index from;
  Index to;
  double volume;
};

/// Cut inflows so that no cell gains more than its room (c_max W A - m A, >= 0) in the sub-step.
/// A cell whose net gain sum(in) - sum(out) exceeds its room has all its inflows scaled by
/// alpha = (room + out) / in; that lowers other cells' outflows, so the cut is repeated (it only
/// ever lowers volumes, and stops when no cell exceeds its room). After `max_passes` the cells
/// still over are cut by room / in, ignoring their outflow, which is always enough. Outflows are
/// never raised, so no cell loses more than the positivity limit allowed. Returns whether any
/// inflow was cut.
inline bool limit_to_room(std::vector<Transfer>& transfers, const std::vector<double>& room,
                          std::vector<double>& in, std::vector<double>& out, std::vector<double>& alpha,
                          int max_passes = 30) {
  const std::size_t n = room.size();
  bool cut_any = false;
  for (int pass = 0; pass <= max_passes; ++pass) {
    std::fill(in.begin(), in.end(), 0.0);
    std::fill(out.begin(), out.end(), 0.0);
    for (const auto& t : transfers) {
      in[static_cast<std::size_t>(t.to)] += t.volume;
      if (t.from >= 0) out[static_cast<std::size_t>(t.from)] += t.volume;
    }
    bool over = false;
    for (std::size_t i = 0; i < n; ++i) {
      alpha[i] = 1.0;
      if (in[i] <= 0.0) continue;
      // Rounding slack: a gain within 1e-13 of the room is not an excess.
      if (in[i] - out[i] > room[i] + 1e-13 * (room[i] + in[i])) {
        const double kept = pass < max_passes ? room[i] + out[i] : room[i];
        alpha[i] = std::clamp(kept / in[i], 0.0, 1.0);
        over = true;
      }
    }
    if (!over) return cut_any;
    cut_any = true;
    for (auto& t : transfers) t.volume *= alpha[static_cast<std::size_t>(t.to)];
  }
  return cut_any;
}

}  // namespace proppant::fracture::detail
