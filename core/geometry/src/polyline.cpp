#include "inkshape/core/geometry/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "inkshape/core/geometry/plane.h"

namespace inkshape::core {

double signed_area(const std::vector<Eigen::Vector2d>& c) {
  double a = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) a += plane::cross(c[i], c[(i + 1) % c.size()]);
  return a / 2.0;
}

double polyline_length(const std::vector<Eigen::Vector2d>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

std::vector<Eigen::Vector2d> resample_polyline(const std::vector<Eigen::Vector2d>& points, double spacing) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : points) {
    if (!p.allFinite()) continue;
    if (out.empty()) {
      out.push_back(p);
      continue;
    }
    const double d = (p - out.back()).norm();
    if (d < spacing) continue;
    // A tablet samples densely; a document may hold only corners. Long segments get points at
    // the spacing so that every part of the contour is constrained.
    const int pieces = static_cast<int>(std::floor(d / spacing));
    const Eigen::Vector2d from = out.back();
    for (int k = 1; k < pieces; ++k) out.push_back(from + (p - from) * (static_cast<double>(k) / pieces));
    out.push_back(p);
  }
  return out;
}

double contour_width(const std::vector<Eigen::Vector2d>& c) {
  const std::size_t n = c.size();
  std::size_t ia = 0, ib = 0;
  double best = -1.0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (const double d = (c[i] - c[j]).squaredNorm(); d > best) {
        best = d;
        ia = i;
        ib = j;
      }
  const Eigen::Vector2d mid = 0.5 * (c[ia] + c[ib]);
  const Eigen::Vector2d axis = (c[ib] - c[ia]).normalized();
  const Eigen::Vector2d perp(-axis.y(), axis.x());
  // The nearest crossing of the perpendicular on each side of the axis. For shapes symmetric about
  // the perpendicular both are the seed's "closest point"; taking half their sum keeps the measure
  // from collapsing to 0 when the midpoint lies on the contour (a triangle's hypotenuse).
  double above = std::numeric_limits<double>::infinity(), below = above;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = c[i], b = c[(i + 1) % n];
    const Eigen::Vector2d s = b - a;
    const double den = plane::cross(perp, s);
    if (std::abs(den) < 1e-15) continue;
    const double u = plane::cross(a - mid, perp) / den;  // along the segment
    if (u < 0.0 || u > 1.0) continue;
    const double t = plane::cross(a - mid, s) / den;           // along the perpendicular
    if (std::abs(t) < 1e-9 * std::sqrt(best)) continue;  // the midpoint itself lies on the contour
    if (t > 0)
      above = std::min(above, t);
    else
      below = std::min(below, -t);
  }
  const double axis_length = std::sqrt(best);
  double width;
  if (std::isfinite(above) && std::isfinite(below))
    width = 0.5 * (above + below);
  else if (std::isfinite(above) || std::isfinite(below))
    width = 0.5 * std::min(above, below);
  else {  // no crossing (a degenerate contour): the nearest point instead
    width = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& p : c) width = std::min(width, (p - mid).norm());
  }
  // Never thinner than 2 % of the length: the plus points must leave the drawing plane.
  return std::max(width, 0.02 * axis_length);
}

}  // namespace inkshape::core
