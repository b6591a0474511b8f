#include "inkshape/core/completion/completion_energy.h"

#include <cmath>

#include "inkshape/core/geometry/plane.h"

namespace inkshape::core {

// seed §3.4.3, Figure 3.11.
CubicBezier completion_curve(const Eigen::Vector2d& a, const Eigen::Vector2d& da, const Eigen::Vector2d& b,
                             const Eigen::Vector2d& db) {
  const double handle = (b - a).norm() / 3.0;
  return {{a, a + handle * da.normalized(), b + handle * db.normalized(), b}};
}

CurveMeasure measure_curve(const std::vector<Eigen::Vector2d>& c, const CompletionEnergyOptions& o) {
  const double unit = o.canvas_width_px / kCanvasWorldWidth;
  double length = 0.0, turning = 0.0;
  for (std::size_t i = 1; i < c.size(); ++i) {
    length += (c[i] - c[i - 1]).norm() / unit;
    if (i + 1 < c.size()) {
      const Eigen::Vector2d e0 = c[i] - c[i - 1], e1 = c[i + 1] - c[i];
      if (e0.squaredNorm() > 0 && e1.squaredNorm() > 0) turning += plane::angle_between(e0, e1);
    }
  }
  return {length, turning};
}

// seed §3.4.3, Figure 3.12.
double curve_energy(const std::vector<Eigen::Vector2d>& c, const CompletionEnergyOptions& o) {
  const CurveMeasure m = measure_curve(c, o);
  return std::exp(m.length) * m.turning;
}

double endpoint_energy(const Eigen::Vector2d& da, const Eigen::Vector2d& db, const CompletionEnergyOptions& o) {
  const Eigen::Vector2d ta = da.normalized(), tb = -db.normalized();
  const double angle = plane::angle_between(ta, tb);
  if (angle <= o.epsilon1) return 0.0;
  if (angle < o.epsilon2) return 1.0;
  return std::exp(angle - o.epsilon2);
}

double completion_energy(const Eigen::Vector2d& a, const Eigen::Vector2d& da, const Eigen::Vector2d& b,
                         const Eigen::Vector2d& db, const CompletionEnergyOptions& o) {
  return curve_energy(completion_curve(a, da, b, db).sample(o.samples), o) + endpoint_energy(da, db, o);
}

}  // namespace inkshape::core
