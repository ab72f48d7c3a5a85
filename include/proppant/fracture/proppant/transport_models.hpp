#pragma once
/// \file
/// The four transport models compared in section 5.3.1 of the dissertation, as named
/// compositions of ProppantTransport (transport.hpp):
///
/// | alias                     | settling (vertical)          | slip (horizontal)  | section 5.3.1 panel |
/// |---------------------------|------------------------------|--------------------|-------------------------|
/// | StokesTransport           | Stokes (4.2)                 | none, h = 1        | "Stokes settling" | |
/// LiuTransport              | Liu's corrected Stokes (5.1) | none, h = 1        | "Corrected Stokes"      |
/// | StokesSlipTransport       | Stokes (4.2)                 | h(c, d/W) (5.2)    | "Stokes + CFD-DEM h" |
/// | LiuSlipTransport          | Liu's corrected Stokes (5.1) | h(c, d/W) (5.2)    | "Corrected Stokes + h" |
///
/// LiuSlipTransport is the dissertation's proposed model (Figures 5.3-5.6, bottom right). Each alias
/// takes the face reconstruction as its parameter (default: first-order donor cell; Muscl<VanLeer>
/// is the limited second-order option).

#include "proppant/fracture/proppant/reconstruction.hpp"
#include "proppant/fracture/proppant/settling.hpp"
#include "proppant/fracture/proppant/slip.hpp"
#include "proppant/fracture/proppant/transport.hpp"

namespace proppant::fracture {

/// Stokes settling, no slip.
template <Reconstruction Scheme = DonorCell>
using StokesTransport = ProppantTransport<StokesSettling, NoSlip, Scheme>;
/// Liu's corrected Stokes settling (5.1), no slip.
template <Reconstruction Scheme = DonorCell>
using LiuTransport = ProppantTransport<LiuSettling, NoSlip, Scheme>;
/// Stokes settling with the CFD-DEM slip h(c, d/W) (5.2).
template <Reconstruction Scheme = DonorCell>
using StokesSlipTransport = ProppantTransport<StokesSettling, BlytonSlip, Scheme>;
/// Liu's corrected Stokes settling (5.1) with the CFD-DEM slip h(c, d/W) (5.2): the dissertation's model.
template <Reconstruction Scheme = DonorCell>
using LiuSlipTransport = ProppantTransport<LiuSettling, BlytonSlip, Scheme>;

}  // namespace proppant::fracture
