#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/sketch/stroke.h"

namespace inkshape::core {

/// A contour stroke on its way through the cleanup (docs/contour_labels.md §3): its points in
/// canvas pixels with their pressure and time, whether it is a closed loop (its last point joins
/// its first; the first is not repeated), and the input strokes it was made from, in order.
struct CleanStroke {
  std::vector<StrokePoint> points;
  bool closed = false;
  std::vector<int> sources;
};

/// A stroke point's position.
inline Eigen::Vector2d position(const StrokePoint& p) { return {p.x, p.y}; }

/// The point a fraction u of the way from a to b, its pressure and time too.
StrokePoint lerp(const StrokePoint& a, const StrokePoint& b, double u);

/// The stroke's length, with a closed one's closing segment.
double stroke_length(const CleanStroke& s);

/// The direction of travel at an end, as the chord to the first point at least `chord` px away
/// (jitter on the last samples does not turn it): leaving the start, or arriving at the end.
Eigen::Vector2d travel_direction(const std::vector<StrokePoint>& p, bool at_start, double chord);

/// The part of an open polyline within `arc` px of an end, as the indices of its points from the
/// end inward (the end first).
std::vector<std::size_t> end_window(const std::vector<StrokePoint>& p, bool at_start, double arc);

}  // namespace inkshape::core
