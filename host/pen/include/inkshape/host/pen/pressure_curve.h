#pragma once

namespace inkshape::host {

/// A pressure response curve: the cubic Bezier from (0,0) to (1,1) with control points
/// (x1,y1), (x2,y2), as Wacom's and libinput's pressure curves are given. The default is linear.
struct PressureCurve {
  double x1 = 1.0 / 3, y1 = 1.0 / 3, x2 = 2.0 / 3, y2 = 2.0 / 3;

  /// Maps a normalized pressure in [0,1] through the curve.
  double apply(double p) const;
  bool is_linear() const;
};

}  // namespace inkshape::host
