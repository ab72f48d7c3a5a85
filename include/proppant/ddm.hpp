#pragma once
/// \file
/// Layer umbrella: the 3D displacement discontinuity method of chapter 7 (eq. 7.1-7.9):
/// rectangular elements with all three DD components, influence assembly, dense / GMRES / FFT
/// solvers, the fracture-network builder of Figure 7.3 and the non-penetration solve.

#include "proppant/core/solvers/gmres.hpp"
#include "proppant/core/solvers/linear_operator.hpp"
#include "proppant/ddm/contact_conditions.hpp"
#include "proppant/ddm/coplanar_operator.hpp"
#include "proppant/ddm/elastic_medium.hpp"
#include "proppant/ddm/element_kernel.hpp"
#include "proppant/ddm/influence_matrix.hpp"
#include "proppant/ddm/network/fracture_network.hpp"
#include "proppant/ddm/network/natural_fracture_crossing.hpp"
#include "proppant/ddm/network_operator.hpp"
#include "proppant/ddm/non_penetration.hpp"
#include "proppant/ddm/rectangular_element.hpp"
#include "proppant/ddm/remote_stress.hpp"
#include "proppant/ddm/solvers/dense_solvers.hpp"
