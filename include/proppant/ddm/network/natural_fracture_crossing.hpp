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
    /// Junction treatment (docs/ddm.md, "Acute junctions"). 0: the uniform mesh of the
    /// dissertation. c in (0, 1]: both fractures are graded toward the intersection line so
    /// that an element's size across the junction is at most c times its distance from the
    /// other fracture (NF element k spans [g r^k, g r^(k+1)] from the junction, r = 1 + c sin
    /// theta; the HF is cut at the projections of those edges), and the NF stops short of the
    /// HF by the gap g = junction_gap (an uncracked ligament: the innermost element, whose
    /// collocation point is always within c of the HF, is left out).
    double junction_grading = 0.0;
    double junction_gap = 0.1;  ///< g [m], used when junction_grading > 0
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
      require_in_range(c, "junction_grading", p.junction_grading, 0.0, 1.0);
      if (p.junction_grading > 0)
        require_in_range(c, "junction_gap", p.junction_gap, 0.0, p.natural_length / 2, Bound::open,
                         Bound::open);
    }
    // The two-line special case of the general builder: the HF with an element edge at X = L1,
    // and (optionally) the NF centred on the intersection (cut there automatically).
    const double L1 = p.hydraulic_length_1, L = p.hydraulic_length_1 + p.hydraulic_length_2;
    const bool graded = p.include_natural && p.junction_grading > 0;
    std::vector<double> hf_cuts{L1 - L / 2}, nf_cuts;  // NF: distances from the junction
    const double t = p.angle_deg * pi / 180, half = p.natural_length / 2;
    if (graded) {
      const double r = 1 + p.junction_grading * std::sin(t);
      for (double s = p.junction_gap; s < half * (1 - 1e-9); s *= r) {
        nf_cuts.push_back(s);
        const double x = s * std::abs(std::cos(t));
        if (x > 1e-9 * L) {
          if (L1 + x < L) hf_cuts.push_back(L1 - L / 2 + x);
          if (L1 - x > 0) hf_cuts.push_back(L1 - L / 2 - x);
        }
      }
    }
    std::vector<RectangularFracture> f{{Vec3(L / 2, 0, p.hydraulic_height / 2),
                                        Vec3::UnitX(),
                                        Vec3::UnitZ(),
                                        L,
                                        p.hydraulic_height,
                                        FractureKind::hydraulic,
                                        hf_cuts,
                                        {}}};
    const Vec3 junction(L1, 0, p.natural_offset + p.natural_height / 2);
    if (graded) {  // two branches from the gap outwards, each along the strike
      const Vec3 e(std::cos(t), std::sin(t), 0.0);
      const double len = half - p.junction_gap, mid = p.junction_gap + len / 2;
      for (int side : {1, -1}) {
        RectangularFracture b =
            RectangularFracture::vertical(junction + side * mid * e, p.angle_deg, len, p.natural_height);
        for (double s : nf_cuts)
          if (s > p.junction_gap * (1 + 1e-9)) b.length_cuts.push_back(side * (s - mid));
        f.push_back(std::move(b));
      }
    } else if (p.include_natural) {
      f.push_back(RectangularFracture::vertical(junction, p.angle_deg, p.natural_length, p.natural_height));
    }
    FractureNetwork net = build_fracture_network(f, {p.element_size, true});
    // Section 7.3.1's columns: the HF column left of X = L1, the NF columns either side of it.
    const MeshedFracture& hf = net.fractures[0];
    Index i1 = 0;
    while (hf.length_edges[static_cast<std::size_t>(i1 + 1)] < L1 - L / 2 - 1e-9 * L) ++i1;
    for (Index k = 0; k < hf.n_height; ++k) net.hydraulic_column.push_back(hf.element(i1, k));
    if (graded) {  // the columns at the gap
      const MeshedFracture &plus = net.fractures[1], &minus = net.fractures[2];
      for (Index k = 0; k < plus.n_height; ++k) {
        net.natural_column_minus.push_back(minus.element(minus.n_length - 1, k));
        net.natural_column_plus.push_back(plus.element(0, k));
      }
    } else if (p.include_natural) {
      const MeshedFracture& nf = net.fractures[1];
      const Index mid = nf.n_length / 2;  // the cut at the centre splits it evenly
      for (Index k = 0; k < nf.n_height; ++k) {
        net.natural_column_minus.push_back(nf.element(mid - 1, k));
        net.natural_column_plus.push_back(nf.element(mid, k));
      }
    }
    return net;
  }
};

}  // namespace proppant::ddm
