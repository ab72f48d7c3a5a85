#pragma once
/// \file
/// Fracture-network builder of Figure 7.3: a vertical hydraulic fracture crossed by a vertical
/// natural fracture, meshed with rectangular displacement-discontinuity elements; a special case
/// of build_fracture_network (network/fracture_network.hpp).
///
/// Geometry (global frame: X along the hydraulic fracture = sigma_Hmax, Y = sigma_hmin, Z up):
///  - hydraulic fracture: plane Y = 0, X in [0, L1 + L2], Z in [0, H1];
///  - natural fracture: vertical, through the line X = L1, Y = 0, at angle theta to the
///    hydraulic fracture in the horizontal plane, extending L3/2 to either side of the
///    intersection, Z in [H3, H3 + H2]. Its dimensionless location is L1 / (L1 + L2).
///  H3 is read as the height of the natural fracture's bottom above the hydraulic fracture's
///  bottom (the text of section 7.3.3 does not define it; Figure 7.3 is not in the text).
/// Mesh: element size h (the dissertation uses 20 elements in height, h = H1 / 20); each length
/// is divided into max(1, round(length / h)) equal elements, so an element edge always lies on
/// the intersection line and the rows fit the heights exactly.
/// Reporting (section 7.3.1): W_hyd is the opening of the hydraulic-fracture column next to the
/// intersection (X = L1 - a), W_nat that of the natural-fracture columns next to it (mean of
/// the two sides), both at mid-height (mean of the two central rows for an even row count).
/// Units: lengths [m], angle [deg].

#include <cmath>
#include <string>
#include <vector>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"
#include "proppant/ddm/network/fracture_network.hpp"
#include "proppant/ddm/rectangular_element.hpp"

namespace proppant::ddm {

/// Opening at mid-height of a column (mean of the two central rows when the count is even).
inline double mid_height_opening(const std::vector<Index>& column, const VecX& D) {
  if (column.empty()) return 0.0;
  const std::size_t n = column.size();
  auto w = [&](std::size_t k) { return -D[3 * column[k] + 2]; };
  return n % 2 ? w(n / 2) : 0.5 * (w(n / 2 - 1) + w(n / 2));
}

/// Widths reported in section 7.3 [m].
struct NetworkWidths {
  double hydraulic = 0.0;      ///< W_hyd
  double natural = 0.0;        ///< W_nat (mean of both sides)
  double natural_plus = 0.0;   ///< W_nat on the +Y side
  double natural_minus = 0.0;  ///< W_nat on the -Y side
};

inline NetworkWidths network_widths(const FractureNetwork& net, const VecX& D) {
  NetworkWidths w;
  w.hydraulic = mid_height_opening(net.hydraulic_column, D);
  w.natural_plus = mid_height_opening(net.natural_column_plus, D);
  w.natural_minus = mid_height_opening(net.natural_column_minus, D);
  w.natural = 0.5 * (w.natural_plus + w.natural_minus);
  return w;
}

/// Geometry of Figure 7.3. Defaults: the base case of section 7.3.1.
struct NaturalFractureCrossing {
  struct Params {
    double hydraulic_length_1 = 76.2;  ///< L1, from the HF's end to the intersection [m]
    double hydraulic_length_2 = 76.2;  ///< L2, from the intersection to the other end [m]
    double hydraulic_height = 60.96;   ///< H1 [m]
    double natural_length = 6.096;     ///< L3, total, centred on the intersection [m]
    double natural_height = 60.96;     ///< H2 [m]
    double natural_offset = 0.0;       ///< H3, NF bottom above the HF bottom [m]
    double angle_deg = 60.0;           ///< theta, NF strike relative to the HF [deg], in (0, 180)
    double element_size = 60.96 / 20;  ///< h, target element edge [m]
    bool include_natural = true;       ///< false: the hydraulic fracture alone
  };

  /// Set L1, L2 from a total length and the dimensionless location L1 / (L1 + L2).
  static Params with_location(Params p, double total_length, double location) {
    require_positive("NaturalFractureCrossing", "total_length", total_length);
    require_in_range("NaturalFractureCrossing", "location", location, 0.0, 1.0, Bound::open, Bound::open);
    p.hydraulic_length_1 = location * total_length;
    p.hydraulic_length_2 = (1.0 - location) * total_length;
    return p;
  }

  static FractureNetwork build(const Params& p) {
    const char* c = "NaturalFractureCrossing";
    require_positive(c, "hydraulic_length_1", p.hydraulic_length_1);
    require_positive(c, "hydraulic_length_2", p.hydraulic_length_2);
    require_positive(c, "hydraulic_height", p.hydraulic_height);
    require_positive(c, "element_size", p.element_size);
    if (p.include_natural) {
      require_positive(c, "natural_length", p.natural_length);
      require_in_range(c, "natural_height", p.natural_height, 0.0, p.hydraulic_height, Bound::open);
      require_in_range(c, "angle_deg", p.angle_deg, 0.0, 180.0, Bound::open, Bound::open);
      require_in_range(c, "natural_offset", p.natural_offset, 0.0, p.hydraulic_height - p.natural_height);
    }
    // The two-line special case of the general builder: the HF with an element edge at X = L1,
    // and (optionally) the NF centred on the intersection (cut there automatically).
    const double L1 = p.hydraulic_length_1, L = p.hydraulic_length_1 + p.hydraulic_length_2;
    std::vector<RectangularFracture> f{{Vec3(L / 2, 0, p.hydraulic_height / 2),
                                        Vec3::UnitX(),
                                        Vec3::UnitZ(),
                                        L,
                                        p.hydraulic_height,
                                        FractureKind::hydraulic,
                                        {L1 - L / 2},
                                        {}}};
    if (p.include_natural)
      f.push_back(RectangularFracture::vertical(Vec3(L1, 0, p.natural_offset + p.natural_height / 2),
                                                p.angle_deg, p.natural_length, p.natural_height));
    FractureNetwork net = build_fracture_network(f, {p.element_size, true});
    // Section 7.3.1's columns: the HF column left of X = L1, the NF columns either side of it.
    const MeshedFracture& hf = net.fractures[0];
    Index i1 = 0;
    while (hf.length_edges[static_cast<std::size_t>(i1 + 1)] < L1 - L / 2 - 1e-9 * L) ++i1;
    for (Index k = 0; k < hf.n_height; ++k) net.hydraulic_column.push_back(hf.element(i1, k));
    if (p.include_natural) {
      const MeshedFracture& nf = net.fractures[1];
      const Index half = nf.n_length / 2;  // the cut at the centre splits it evenly
      for (Index k = 0; k < nf.n_height; ++k) {
        net.natural_column_minus.push_back(nf.element(half - 1, k));
        net.natural_column_plus.push_back(nf.element(half, k));
      }
    }
    return net;
  }
};

}  // namespace proppant::ddm
