#pragma once
/// \file
/// Regularised delta kernels of the immersed-boundary method: delta_h(x) = phi(x/h) phi(y/h)
/// phi(z/h) / (h_x h_y h_z), with phi one of
///   - RomaPeskinBerger3: Roma, Peskin & Berger (1999, J. Comput. Phys. 153:509-534), the 3-point
///     kernel Uhlmann (2005) used:
///       phi(r) = (1 + sqrt(1 - 3 r^2)) / 3                      for |r| <= 1/2,
///                (5 - 3|r| - sqrt(1 - 3 (1 - |r|)^2)) / 6       for 1/2 <= |r| <= 3/2, else 0;
///   - Peskin4: Peskin (2002, Acta Numerica 11:479-517), the 4-point kernel:
///       phi(r) = (3 - 2|r| + sqrt(1 + 4|r| - 4 r^2)) / 8        for |r| <= 1,
///                (5 - 2|r| - sqrt(-7 + 12|r| - 4 r^2)) / 8      for 1 <= |r| <= 2, else 0.
/// Both satisfy, for every shift x, the discrete moment conditions sum_j phi(x - j) = 1 and
/// sum_j (x - j) phi(x - j) = 0 (so interpolation is exact for linear fields and spreading
/// conserves force and torque to first order) and sum_j phi(x - j)^2 = C, with C = 1/2 for the
/// 3-point and 3/8 for the 4-point kernel (translation-invariant interaction strength); Peskin4
/// adds the even-odd condition sum_{j even} phi = sum_{j odd} phi = 1/2. These are tested in
/// tests/coupling/delta_kernel.test.cpp. Units: r in cells.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <string_view>

namespace proppant::coupling {

/// Roma, Peskin & Berger (1999) 3-point kernel (support 3 cells).
struct RomaPeskinBerger3 {
  static constexpr std::string_view name() { return "RomaPeskinBerger3"; }
  static constexpr double half_width = 1.5;  ///< support radius [cells]
  static double phi(double r) {
    const double a = std::abs(r);
    if (a <= 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * a * a)) / 3.0;
    if (a <= 1.5) {
      const double b = 1.0 - a;
      return (5.0 - 3.0 * a - std::sqrt(std::max(0.0, 1.0 - 3.0 * b * b))) / 6.0;
    }
    return 0.0;
  }
};

/// Peskin (2002) 4-point kernel (support 4 cells).
struct Peskin4 {
  static constexpr std::string_view name() { return "Peskin4"; }
  static constexpr double half_width = 2.0;  ///< support radius [cells]
  static double phi(double r) {
    const double a = std::abs(r);
    if (a <= 1.0) return (3.0 - 2.0 * a + std::sqrt(1.0 + 4.0 * a - 4.0 * a * a)) / 8.0;
    if (a <= 2.0) return (5.0 - 2.0 * a - std::sqrt(std::max(0.0, -7.0 + 12.0 * a - 4.0 * a * a))) / 8.0;
    return 0.0;
  }
};

/// A delta kernel policy: a name, its support radius in cells and the 1D profile phi(r).
template <class K>
concept DeltaKernel = requires(double r) {
  // Printed in logs and benchmark labels.
  { K::name() } -> std::convertible_to<std::string_view>;
  // The stencil loops need the support to know which cells to visit.
  { K::half_width } -> std::convertible_to<double>;
  // The 1D profile; the 3D kernel is the tensor product.
  { K::phi(r) } -> std::convertible_to<double>;
};

}  // namespace proppant::coupling
