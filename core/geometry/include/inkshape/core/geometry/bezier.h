#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace inkshape::core {

/// A cubic Bezier curve in canvas pixels.
struct CubicBezier {
  std::array<Eigen::Vector2d, 4> p;
  Eigen::Vector2d at(double t) const;
  /// n + 1 points at uniform parameter steps, both ends included.
  std::vector<Eigen::Vector2d> sample(int n) const;
};

}  // namespace inkshape::core
