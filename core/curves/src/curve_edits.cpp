#include "inkshape/core/curves/curve_edits.h"

#include <cmath>
#include <string>

#include "inkshape/core/curves/epipolar_lines.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

void check_point(const std::vector<Eigen::Vector3d>& curve, std::size_t i) {
  if (i >= curve.size())
    throw InvalidInput("the curve has no point " + std::to_string(i + 1) + " (it has " + std::to_string(curve.size()) +
                       ")");
}

}  // namespace

// seed §5.1.2, simple editing.
std::vector<Eigen::Vector3d> move_along_sight_lines(const std::vector<Eigen::Vector3d>& curve, const Camera& previous,
                                                    const Camera& current, std::size_t first, std::size_t last,
                                                    std::size_t anchor, const Eigen::Vector2d& to) {
  check_point(curve, last);
  check_point(curve, anchor);
  if (first > last || anchor < first || anchor > last)
    throw InvalidInput("the point dragged must lie in the range of points moved");
  (void)epipolar_lines({curve[anchor]}, previous, current);  // refuses views too alike
  const double t = sight_line_parameter(curve[anchor], previous, current, to);
  std::vector<Eigen::Vector3d> out = curve;
  for (std::size_t i = first; i <= last; ++i) out[i] += t * previous.sight_line(curve[i]).direction;
  return out;
}

// seed §5.1.2, "shear" the stroke by dragging just one of the points.
std::vector<Eigen::Vector3d> shear_curve(const std::vector<Eigen::Vector3d>& curve, const Camera& previous,
                                         const Camera& current, std::size_t index, const Eigen::Vector2d& to) {
  check_point(curve, index);
  if (index == 0 || index + 1 == curve.size()) throw InvalidInput("a shear drags an interior point: the ends stay");
  const Eigen::Vector3d c = move_along_sight_lines(curve, previous, current, index, index, index, to)[index];
  const Eigen::Vector3d& a = curve.front();
  const Eigen::Vector3d& b = curve.back();
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.norm() < 1e-9 * (b - a).squaredNorm())
    throw InvalidInput("the dragged point is in line with the ends: the shear has no plane");
  std::vector<Eigen::Vector3d> out = curve;
  for (std::size_t i = 1; i + 1 < curve.size(); ++i) {
    const Eigen::Vector3d d = previous.sight_line(curve[i]).direction;
    const double along = d.dot(n);
    if (std::abs(along) < 1e-9 * n.norm())
      throw InvalidInput("point " + std::to_string(i + 1) + "'s sight line runs along the shear's plane");
    out[i] = curve[i] + ((a - curve[i]).dot(n) / along) * d;
  }
  return out;
}

}  // namespace inkshape::core
