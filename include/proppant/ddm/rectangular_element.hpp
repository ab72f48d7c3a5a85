#pragma once
/// \file
/// A rectangular displacement-discontinuity element (Figure 7.1): centre, local orthonormal
/// frame (x1 along the length 2a, x2 along the height 2b, x3 = x1 x x2 the normal) and
/// half-lengths a, b. Units: [m].
///
/// Sign convention (7.1): D_i = u_i(x1, x2, 0-) - u_i(x1, x2, 0+), the 0+ side being the one the
/// normal e3 points into. With this convention an opening element has D3 < 0: the opening
/// (width) is w = -D3. Stresses are tension-positive.

#include <cmath>

#include "proppant/core/error.hpp"
#include "proppant/core/types.hpp"

namespace proppant::ddm {

/// One rectangular element. `frame()` holds the local axes e1, e2, e3 as its columns (global
/// components), so local = frame^T (global - centre). The only ways to build one are make()
/// and the default (unit square at the origin): its fields are private, so an element with a
/// zero or non-finite size, or with axes that are not orthonormal, cannot exist.
class RectangularElement {
 public:
  RectangularElement() = default;  ///< 1 m x 1 m square in the plane z = 0 at the origin

  /// Element with e1 and e2 given in global components (normalised; e3 = e1 x e2).
  /// Throws InvalidParameter for non-positive or non-finite sizes, a non-finite centre, zero
  /// or non-finite axes, or axes that are not orthogonal.
  static RectangularElement make(const Vec3& centre, const Vec3& length_axis, const Vec3& height_axis,
                                 double half_length, double half_height) {
    require_positive("RectangularElement", "half_length", half_length);
    require_positive("RectangularElement", "half_height", half_height);
    for (int k = 0; k < 3; ++k) require_finite("RectangularElement", "centre", centre[k]);
    const double n1 = length_axis.norm(), n2 = height_axis.norm();
    require_positive("RectangularElement", "|length_axis|", n1);
    require_positive("RectangularElement", "|height_axis|", n2);
    const Vec3 e1 = length_axis / n1, e2 = height_axis / n2;
    const double c = e1.dot(e2);
    if (std::abs(c) > 1e-10) {
      throw_invalid("RectangularElement", "cos(angle between length_axis and height_axis)", c,
                    "[-1e-10, 1e-10] (axes must be orthogonal)");
    }
    RectangularElement e;
    e.centre_ = centre;
    e.frame_.col(0) = e1;
    e.frame_.col(1) = (e2 - c * e1).normalized();  // exactly orthonormal
    e.frame_.col(2) = e.frame_.col(0).cross(e.frame_.col(1));
    e.half_length_ = half_length;
    e.half_height_ = half_height;
    return e;
  }

  /// The same element moved by `offset` [m].
  RectangularElement translated(const Vec3& offset) const {
    return make(centre_ + offset, frame_.col(0), frame_.col(1), half_length_, half_height_);
  }

  const Vec3& centre() const { return centre_; }       ///< element centre, global [m]
  const Mat3& frame() const { return frame_; }         ///< columns e1 (length), e2 (height), e3 (normal)
  double half_length() const { return half_length_; }  ///< a, half-extent along e1 [m]
  double half_height() const { return half_height_; }  ///< b, half-extent along e2 [m]
  Vec3 normal() const { return frame_.col(2); }        ///< e3
  Vec3 to_local(const Vec3& global) const { return frame_.transpose() * (global - centre_); }
  double area() const { return 4.0 * half_length_ * half_height_; }  ///< [m^2]

 private:
  Vec3 centre_ = Vec3::Zero();
  Mat3 frame_ = Mat3::Identity();
  double half_length_ = 0.5;
  double half_height_ = 0.5;
};

}  // namespace proppant::ddm
