// Regularised delta kernels: the discrete moment conditions that define them (Roma, Peskin &
// Berger 1999; Peskin 2002), checked at many shifts, and continuity at the piece joints.
#include <catch2/catch.hpp>

#include <cmath>

#include "proppant/coupling/delta_kernel.hpp"

using namespace proppant::coupling;
using Catch::Matchers::WithinAbs;

namespace {
template <class K>
void check_moments(double square_sum) {
  static_assert(DeltaKernel<K>);
  for (int s = 0; s <= 200; ++s) {
    const double x = -1.0 + 2.0 * s / 200.0 + 1e-3;  // shifts over two cells
    double m0 = 0, m1 = 0, m2 = 0, even = 0;
    for (int j = -5; j <= 5; ++j) {
      const double p = K::phi(x - j);
      CHECK(p >= 0.0);
      m0 += p;
      m1 += (x - j) * p;
      m2 += p * p;
      if (j % 2 == 0) even += p;
    }
    INFO(K::name() << " at shift " << x);
    CHECK_THAT(m0, WithinAbs(1.0, 1e-14));
    CHECK_THAT(m1, WithinAbs(0.0, 1e-14));
    CHECK_THAT(m2, WithinAbs(square_sum, 1e-14));
    if (K::half_width == 2.0) CHECK_THAT(even, WithinAbs(0.5, 1e-14));
  }
  CHECK(K::phi(K::half_width) == 0.0);
  CHECK(K::phi(K::half_width + 0.1) == 0.0);
  CHECK(K::phi(-0.3) == K::phi(0.3));
}
}  // namespace

TEST_CASE("The Roma-Peskin-Berger 3-point kernel sums to 1, has zero first moment and sum of squares 1/2",
          "[coupling][delta]") {
  check_moments<RomaPeskinBerger3>(0.5);
  // Continuous at the joint |r| = 1/2 and equal to 2/3 at 0.
  CHECK_THAT(RomaPeskinBerger3::phi(0.5 - 1e-12), WithinAbs(RomaPeskinBerger3::phi(0.5 + 1e-12), 1e-9));
  CHECK_THAT(RomaPeskinBerger3::phi(0.0), WithinAbs(2.0 / 3.0, 1e-15));
}

TEST_CASE("Peskin's 4-point kernel sums to 1, even and odd to 1/2 each, with sum of squares 3/8",
          "[coupling][delta]") {
  check_moments<Peskin4>(3.0 / 8.0);
  CHECK_THAT(Peskin4::phi(1.0 - 1e-12), WithinAbs(Peskin4::phi(1.0 + 1e-12), 1e-9));
  CHECK_THAT(Peskin4::phi(0.0), WithinAbs(0.5, 1e-15));
}
