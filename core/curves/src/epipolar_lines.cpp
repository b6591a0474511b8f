#include "inkshape/core/curves/epipolar_lines.h"

#include <string>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

// seed §5.1.1: the image of a line is a line; two of its points give it.
std::vector<EpipolarLine> epipolar_lines(const std::vector<Eigen::Vector3d>& curve, const Camera& previous,
                                         const Camera& current) {
  std::vector<EpipolarLine> lines;
  lines.reserve(curve.size());
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const Ray sight = previous.sight_line(curve[i]);
    const Eigen::Vector2d a = current.project(curve[i]).head<2>();
    // A step toward the previous eye that stays in front of the current one.
    const Eigen::Vector2d b = current.project(curve[i] + 0.05 * sight.direction).head<2>();
    if ((b - a).norm() < 1e-6)
      throw InvalidInput("this view looks along the previous view's sight line through point " + std::to_string(i + 1) +
                         ": turn the view further to redraw the curve");
    lines.push_back({a, (b - a).normalized()});
  }
  return lines;
}

// With a = R p and b = R d in the current view's coordinates and X the target in view units, the
// perspective image x = eye (a.x + t b.x) / (eye - a.z - t b.z) is linear in t once multiplied
// out; orthographic is the same with the eye at infinity. Least squares over x and y.
double sight_line_parameter(const Eigen::Vector3d& p, const Camera& previous, const Camera& current,
                            const Eigen::Vector2d& q) {
  const Eigen::Vector3d d = previous.sight_line(p).direction;
  const Eigen::Vector3d a = current.view.rotation * p, b = current.view.rotation * d;
  const double ppu = current.view.pixels_per_unit();
  const Eigen::Vector2d target((q.x() - current.view.canvas.width / 2.0) / ppu,
                               (current.view.canvas.height / 2.0 - q.y()) / ppu);
  double num = 0, den = 0;
  for (int k = 0; k < 2; ++k) {
    double c = b[k], r = target[k] - a[k];  // orthographic: t b = X - a
    if (current.projection == Projection::perspective) {
      const double e = current.eye_distance;
      c = e * b[k] + target[k] * b.z();
      r = target[k] * (e - a.z()) - e * a[k];
    }
    num += c * r;
    den += c * c;
  }
  if (den == 0) throw InvalidInput("this view looks along the previous view's sight line: turn the view further");
  return num / den;
}

}  // namespace inkshape::core
