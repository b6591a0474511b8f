#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

// Small planar helpers shared by the contour-completion files (canvas pixels, y down).
namespace inkshape::core::plane {

/// z of the numeric cross product a x b. Note: canvas y points down, so a visually
/// counter-clockwise turn has a negative numeric cross.
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The angle between directions a and b, in [0, pi].
inline double angle_between(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(std::abs(cross(a, b)), a.dot(b));
}

/// The unit normal on the left of direction d as the user sees the canvas (the surface side of a
/// contour drawn along d; docs/coordinates.md).
inline Eigen::Vector2d user_left(const Eigen::Vector2d& d) { return Eigen::Vector2d(d.y(), -d.x()).normalized(); }

/// The parameter in [0, 1] of the point of segment [a, b] closest to q (0 for a degenerate segment).
inline double segment_parameter(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
  const Eigen::Vector2d ab = b - a;
  return ab.squaredNorm() > 0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
}

/// A canvas point as messages show it: "(x, y)" in whole pixels.
inline std::string describe(const Eigen::Vector2d& p) {
  char b[48];
  std::snprintf(b, sizeof b, "(%.0f, %.0f)", p.x(), p.y());
  return b;
}

/// The crossing point of segments [a0, a1] and [b0, b1], if they cross (touching counts).
inline std::optional<Eigen::Vector2d> segment_crossing(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1,
                                                       const Eigen::Vector2d& b0, const Eigen::Vector2d& b1) {
  const Eigen::Vector2d r = a1 - a0, s = b1 - b0;
  const double d = cross(r, s);
  if (d == 0.0) return std::nullopt;  // parallel: a contour touching another along a stretch is not a generic crossing
  const Eigen::Vector2d q = b0 - a0;
  const double t = cross(q, s) / d, u = cross(q, r) / d;
  if (t < 0 || t > 1 || u < 0 || u > 1) return std::nullopt;
  return a0 + t * r;
}

/// Every crossing of two polylines (open; pass a closed one with its first point repeated last).
inline std::vector<Eigen::Vector2d> polyline_crossings(const std::vector<Eigen::Vector2d>& a,
                                                       const std::vector<Eigen::Vector2d>& b) {
  std::vector<Eigen::Vector2d> out;
  if (a.size() < 2 || b.size() < 2) return out;
  Eigen::Vector2d blo = b[0], bhi = b[0];
  for (const auto& p : b) {
    blo = blo.cwiseMin(p);
    bhi = bhi.cwiseMax(p);
  }
  for (std::size_t i = 1; i < a.size(); ++i) {
    const Eigen::Vector2d lo = a[i - 1].cwiseMin(a[i]), hi = a[i - 1].cwiseMax(a[i]);
    if ((lo.array() > bhi.array()).any() || (hi.array() < blo.array()).any()) continue;
    for (std::size_t j = 1; j < b.size(); ++j) {
      const Eigen::Vector2d l2 = b[j - 1].cwiseMin(b[j]), h2 = b[j - 1].cwiseMax(b[j]);
      if ((lo.array() > h2.array()).any() || (hi.array() < l2.array()).any()) continue;
      if (auto x = segment_crossing(a[i - 1], a[i], b[j - 1], b[j])) out.push_back(*x);
    }
  }
  return out;
}

}  // namespace inkshape::core::plane
