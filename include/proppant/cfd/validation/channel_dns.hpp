#pragma once
/// \file
/// A mean-velocity profile of a turbulent channel DNS in wall units (Moser, Kim & Mansour 1999,
/// shipped in tests/cfd/data/mkm1999/, README there): u+(y+) between the tabulated points, and the
/// bulk velocity U_b+ = int_0^1 u+ d(y/h). Used by the k-epsilon tests and example 09's channel
/// check.

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/io/csv.hpp"

namespace proppant::cfd::validation {

/// Points from the wall to the centre, y/h increasing.
struct ChannelDnsProfile {
  std::vector<double> y_over_h, y_plus, u_plus;

  /// Columns y_over_h, y_plus, u_plus of a CSV file (the mkm1999 *_means.csv files).
  static ChannelDnsProfile read(const std::string& path) {
    const auto t = io::read_csv(path);
    ChannelDnsProfile d{t.column("y_over_h"), t.column("y_plus"), t.column("u_plus")};
    if (d.y_plus.size() < 2 || d.y_over_h.size() != d.y_plus.size() || d.u_plus.size() != d.y_plus.size())
      throw InvalidParameter("ChannelDnsProfile: " + path + " needs >= 2 rows of y_over_h, y_plus, u_plus");
    return d;
  }

  /// u+ at y+, linear between the points; y+ must lie within the table.
  double at(double yp) const {
    require_in_range("ChannelDnsProfile", "y_plus", yp, y_plus.front(), y_plus.back());
    const auto it = std::upper_bound(y_plus.begin(), y_plus.end(), yp);
    const std::size_t i =
        std::clamp<std::size_t>(static_cast<std::size_t>(it - y_plus.begin()), 1, y_plus.size() - 1);
    const double t = (yp - y_plus[i - 1]) / (y_plus[i] - y_plus[i - 1]);
    return u_plus[i - 1] + t * (u_plus[i] - u_plus[i - 1]);
  }

  /// U_b+ by the trapezoid rule over y/h.
  double bulk() const {
    double s = 0.0;
    for (std::size_t i = 1; i < y_plus.size(); ++i)
      s += 0.5 * (u_plus[i] + u_plus[i - 1]) * (y_over_h[i] - y_over_h[i - 1]);
    return s;
  }
};

}  // namespace proppant::cfd::validation
