#pragma once

#include "inkshape/core/sketch/sketch.h"

namespace inkshape::host {

/// A rectangle on the tablet, in the tablet's length unit (mm when the descriptor says so).
struct TabletArea {
  double x = 0, y = 0, width = 0, height = 0;
};

/// Tablet area to canvas pixels with the aspect ratio kept: like a driver's "force proportions",
/// the largest centred part of the active area with the canvas's aspect maps onto the whole
/// canvas, so every pixel is reachable and a circle drawn stays a circle.
class CanvasMapping {
 public:
  CanvasMapping(const TabletArea& active_area, const core::Canvas& canvas);

  /// Tablet position to canvas pixels (not clamped).
  void to_canvas(double tx, double ty, double& px, double& py) const;
  /// Canvas pixels to tablet position: the inverse, used to synthesize traces.
  void to_tablet(double px, double py, double& tx, double& ty) const;
  /// Tablet units per canvas pixel.
  double scale() const { return scale_; }

 private:
  double origin_x_ = 0, origin_y_ = 0, scale_ = 1;
};

}  // namespace inkshape::host
