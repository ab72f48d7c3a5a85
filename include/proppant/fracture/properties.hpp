#pragma once
/// \file
/// Public parameter structs of the planar fracture simulator (chapter 5, Table 5.1): rock, fluid,
/// injection and the layered minimum horizontal stress sigma_hmin(z). Plain aggregates with SI
/// defaults (PyFrac's radial benchmark material, docs/fracture.md), validated once by validate()
/// with the library's "<component>: <parameter> = <value> is outside <range>" messages.
/// The scaled constants of the tip asymptotes (E', K', mu' or M', C') are derived here.

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/io/csv.hpp"

namespace proppant::fracture {

/// sigma_hmin(z): piecewise-constant layers. Layer k holds for interface[k-1] <= z < interface[k]
/// (interface[-1] = -inf, interface[n-1] = +inf); stresses has one entry more than interfaces.
struct StressProfile {
  std::vector<double> interfaces;     ///< increasing layer boundaries z [m]
  std::vector<double> stresses{0.0};  ///< compressive sigma_hmin of each layer [Pa]

  static StressProfile uniform(double sigma) { return {{}, {sigma}}; }

  void validate() const {
    require_in_range("StressProfile", "stresses.size", static_cast<double>(stresses.size()),
                     static_cast<double>(interfaces.size() + 1), static_cast<double>(interfaces.size() + 1));
    for (std::size_t k = 0; k < interfaces.size(); ++k) {
      require_finite("StressProfile", "interfaces", interfaces[k]);
      if (k > 0 && !(interfaces[k] > interfaces[k - 1]))
        throw_invalid(
            "StressProfile", "interfaces", interfaces[k],
            "(" + proppant::detail::format_value(interfaces[k - 1]) + ", inf) (interfaces must increase)");
    }
    for (double s : stresses) require_finite("StressProfile", "stresses", s);
  }
  double operator()(double z) const {
    std::size_t k = 0;
    while (k < interfaces.size() && z >= interfaces[k]) ++k;
    return stresses[k];
  }

  /// Read a table with columns z_bottom, sigma_hmin (one row per layer, bottom to top, SI units):
  /// layer k spans from its z_bottom to the next row's; the first layer extends downwards.
  static StressProfile read(const std::filesystem::path& path) {
    const io::CsvTable t = io::read_csv(path);
    const auto z = t.column("z_bottom"), s = t.column("sigma_hmin");
    if (z.empty()) throw IoError("StressProfile: '" + path.string() + "' has no layers");
    StressProfile p;
    p.stresses = s;
    p.interfaces.assign(z.begin() + 1, z.end());
    p.validate();
    return p;
  }
};

/// Homogeneous, isotropic, linear-elastic rock (Table 5.1 gives G, nu, K_IC, C_L).
struct Solid {
  double youngs_modulus = 3.3e10;     ///< E [Pa]
  double poisson_ratio = 0.4;         ///< nu [-], in [0, 0.5)
  double toughness = 0.5;             ///< K_Ic [Pa m^(1/2)]
  double leak_off_coefficient = 0.0;  ///< Carter's C_L [m/s^(1/2)], per face
  double pore_pressure = 0.0;         ///< no leak-off where the fluid pressure is at or below it [Pa]
  StressProfile stress{};             ///< sigma_hmin(z) [Pa]

  void validate() const {
    require_positive("fracture::Solid", "youngs_modulus", youngs_modulus);
    require_in_range("fracture::Solid", "poisson_ratio", poisson_ratio, 0.0, 0.5, Bound::closed, Bound::open);
    require_non_negative("fracture::Solid", "toughness", toughness);
    require_non_negative("fracture::Solid", "leak_off_coefficient", leak_off_coefficient);
    require_finite("fracture::Solid", "pore_pressure", pore_pressure);
    stress.validate();
  }
  /// E' = E / (1 - nu^2) [Pa].
  double plane_strain_modulus() const { return youngs_modulus / (1.0 - poisson_ratio * poisson_ratio); }
  /// K' = (32/pi)^(1/2) K_Ic [Pa m^(1/2)].
  double scaled_toughness() const { return std::sqrt(32.0 / pi) * toughness; }
  /// C' = 2 C_L [m/s^(1/2)].
  double scaled_leak_off() const { return 2.0 * leak_off_coefficient; }
};

/// Power-law fracturing fluid tau = k gamma^n (n = 1: Newtonian, k = mu). mu = 0 is the inviscid
/// (toughness-vertex) limit, solved with uniform pressure.
struct Fluid {
  double consistency = 1.1e-3;  ///< k [Pa s^n] (the viscosity mu for n = 1), >= 0
  double flow_index = 1.0;      ///< n [-], in (0.1, 2)
  double density = 1000.0;      ///< rho_f [kg/m^3]

  void validate() const {
    require_non_negative("fracture::Fluid", "consistency", consistency);
    require_in_range("fracture::Fluid", "flow_index", flow_index, 0.1, 2.0, Bound::open, Bound::open);
    require_positive("fracture::Fluid", "density", density);
  }
  bool inviscid() const { return consistency == 0.0; }
  /// M' = 2^(n+1) (2n+1)^n / n^n k; for n = 1 this is mu' = 12 mu [Pa s^n].
  double scaled_consistency() const {
    const double n = flow_index;
    return std::pow(2.0, n + 1.0) * std::pow(2.0 * n + 1.0, n) / std::pow(n, n) * consistency;
  }
};

/// Fluid injected into the simulated fracture: a piecewise-constant rate schedule at a point, or
/// spread evenly over a perforated interval of the well line x = x0 (Figure 5.1).
struct Injection {
  std::vector<double> times{0.0};   ///< start of each stage [s], increasing
  std::vector<double> rates{1e-3};  ///< rate of each stage into this fracture [m^3/s], >= 0
  double x = 0.0;                   ///< well position along the length [m]
  double z = 0.0;                   ///< centre of the perforated interval [m]
  double perforation_height = 0.0;  ///< 0: point source (one cell); else cells within z +- h/2 [m]

  void validate() const {
    require_in_range("fracture::Injection", "rates.size", static_cast<double>(rates.size()),
                     static_cast<double>(times.size()), static_cast<double>(times.size()));
    require_in_range("fracture::Injection", "times.size", static_cast<double>(times.size()), 1, 1e6);
    for (std::size_t k = 0; k < times.size(); ++k) {
      require_finite("fracture::Injection", "times", times[k]);
      if (k > 0 && !(times[k] > times[k - 1]))
        throw_invalid(
            "fracture::Injection", "times", times[k],
            "(" + proppant::detail::format_value(times[k - 1]) + ", inf) (stages must start in order)");
      require_non_negative("fracture::Injection", "rates", rates[k]);
    }
    require_finite("fracture::Injection", "x", x);
    require_finite("fracture::Injection", "z", z);
    require_non_negative("fracture::Injection", "perforation_height", perforation_height);
  }
  /// Rate of the stage in force at time t [m^3/s] (0 before the first stage).
  double rate(double t) const {
    double q = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k)
      if (t >= times[k]) q = rates[k];
    return q;
  }
  /// The next stage change strictly after t (infinity if none): time steps land on it.
  double next_change(double t) const {
    for (double s : times)
      if (s > t) return s;
    return std::numeric_limits<double>::infinity();
  }
  /// Volume injected over [t0, t1] [m^3].
  double volume(double t0, double t1) const {
    double v = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double a = std::max(t0, times[k]);
      const double b =
          std::min(t1, k + 1 < times.size() ? times[k + 1] : std::numeric_limits<double>::infinity());
      if (b > a) v += rates[k] * (b - a);
    }
    return v;
  }
};

}  // namespace proppant::fracture
