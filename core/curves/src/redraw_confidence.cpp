#include "inkshape/core/curves/redraw_confidence.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inkshape::core {

// docs/curves.md §3d.
double expected_redraw_error(const std::vector<Eigen::Vector3d>& curve, const Camera& previous, const Camera& current,
                             const RedrawConfidenceOptions& o) {
  const std::size_t n = curve.size();
  if (n < 2) return std::numeric_limits<double>::infinity();
  double length = 0, sum = 0;
  for (std::size_t j = 1; j < n; ++j) length += (curve[j] - curve[j - 1]).norm();
  if (length <= 0) return std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector3d step = 0.05 * previous.sight_line(curve[j]).direction;
    const Eigen::Vector2d at = current.project(curve[j]).head<2>();
    const Eigen::Vector2d along = (current.project(curve[j] + step).head<2>() - at) / 0.05;  // px per unit of depth
    const double rate = along.norm();
    if (rate < 1e-6) return std::numeric_limits<double>::infinity();
    const Eigen::Vector2d tangent =
        current.project(curve[std::min(n - 1, j + 1)]).head<2>() - current.project(curve[j > 0 ? j - 1 : 0]).head<2>();
    const double sine = tangent.norm() > 0
                            ? std::abs(along.x() * tangent.y() - along.y() * tangent.x()) / (rate * tangent.norm())
                            : 0.0;
    sum += o.hand_px / (rate * std::max(sine, o.min_sine));
  }
  return sum / static_cast<double>(n) / length;
}

}  // namespace inkshape::core
