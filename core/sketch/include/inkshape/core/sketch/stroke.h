#pragma once

#include <vector>

namespace inkshape::core {

/// One sampled point of a stroke, in canvas pixels (origin top-left, y down).
struct StrokePoint {
  double x = 0;
  double y = 0;
  double pressure = 1;  // 0..1
  double t = 0;         // seconds

  friend bool operator==(const StrokePoint&, const StrokePoint&) = default;
};

/// What drew the stroke: the pen's tip or its eraser end.
enum class Tool { pen, eraser };

/// A stroke as the user drew it.
struct Stroke {
  std::vector<StrokePoint> points;
  Tool tool = Tool::pen;
  bool has_pressure = false;  // pressure came from the device or the document
  bool has_time = false;

  friend bool operator==(const Stroke&, const Stroke&) = default;
};

}  // namespace inkshape::core
