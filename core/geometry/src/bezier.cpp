#include "inkshape/core/geometry/bezier.h"

namespace inkshape::core {

Eigen::Vector2d CubicBezier::at(double t) const {
  const double u = 1.0 - t;
  return u * u * u * p[0] + 3 * u * u * t * p[1] + 3 * u * t * t * p[2] + t * t * t * p[3];
}

std::vector<Eigen::Vector2d> CubicBezier::sample(int n) const {
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) out.push_back(at(static_cast<double>(i) / n));
  return out;
}

}  // namespace inkshape::core
