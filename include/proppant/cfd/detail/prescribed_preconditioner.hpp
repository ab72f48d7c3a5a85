#pragma once
/// \file
/// The box-FFT preconditioner of the prescribed-velocity solve (cfd/prescribed_velocity.hpp;
/// PrescribedVelocity::fft_preconditioner_above): the operator is A = (I - beta eta L)
/// restricted to the fluid unknowns (the faces fixed at a rigid velocity removed) plus the
/// diagonal penalty kappa on the faces next to them. Away from the body A is the box operator
/// M = I - beta eta L, which the box FFT solver inverts; on a penalised face A's diagonal is
/// larger than M's by the factor s = (a + kappa) / a (a = M's diagonal; s up to ~1e6 next to
/// the surface), so M^{-1} alone would be off there by s. The preconditioner is M^{-1} of the
/// symmetrically rescaled residual,
///     z = S^{-1/2} R M^{-1} R^T S^{-1/2} r,   S = diag(s),
/// R^T scattering the unknowns into the box (zero on the fixed faces), one FFT solve, R
/// gathering: symmetric positive definite. (A block variant, FFT on the unpenalised unknowns
/// and Jacobi on the penalised ones, needed 1.2-1.8x its iterations; docs/performance.md.)
/// The FFT part is cfd/immersed_momentum.hpp's BoxHelmholtzPreconditioner, whose scratch must
/// be zero off the unknowns: the fixed faces it writes back are cleared after each application.
/// One application costs a box FFT solve, about eight operator applications on a 48^3 grid.

#include <cmath>
#include <vector>

#include "proppant/cfd/immersed_momentum.hpp"
#include "proppant/core/field.hpp"
#include "proppant/core/types.hpp"

namespace proppant::cfd::detail {

struct ScaledBoxPreconditioner {
  BoxHelmholtzPreconditioner box;   ///< over the packed unknowns; its scratch zero off them
  const VecX* kappa;                ///< penalty per unknown (0: not penalised)
  const VecX* diagonal;             ///< the operator's diagonal per unknown
  const std::vector<Index>* fixed;  ///< the fixed faces (linear indices), cleared in box.scratch
  VecX* masked;                     ///< work vector of the unknowns' size

  void apply_inverse(const VecX& r, VecX& z) const {
    const VecX& kap = *kappa;
    const VecX& d = *diagonal;
    VecX& rr = *masked;
    rr.resize(r.size());
    for (Index k = 0; k < rr.size(); ++k) rr[k] = r[k] / std::sqrt(d[k] / (d[k] - kap[k]));
    box.apply_inverse(rr, z);
    Field3<double>& s = *box.scratch;
    for (const Index q : *fixed) s[q] = 0.0;
    for (Index k = 0; k < z.size(); ++k) z[k] /= std::sqrt(d[k] / (d[k] - kap[k]));
  }
};

}  // namespace proppant::cfd::detail
