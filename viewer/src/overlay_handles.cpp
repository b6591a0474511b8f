#include "inkshape/viewer/overlay_handles.h"

#include <limits>

namespace inkshape::viewer {

std::optional<Eigen::Vector2d> handle_at(const protocol::Overlay& overlay, const Eigen::Vector2d& at, double radius) {
  constexpr std::uint8_t kHandle = 4;  // docs/protocol.md, overlay
  std::optional<Eigen::Vector2d> best;
  double nearest = std::numeric_limits<double>::infinity();
  for (const protocol::Overlay::Curve& c : overlay.curves) {
    if (c.label != kHandle || c.points.size() < 2) continue;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // the square is closed: its last point repeats the first
    for (std::size_t k = 0; k + 1 < c.points.size(); ++k) centre += Eigen::Vector2d(c.points[k][0], c.points[k][1]);
    centre /= static_cast<double>(c.points.size() - 1);
    const double d = (centre - at).norm();
    if (d <= radius && d < nearest) {
      nearest = d;
      best = centre;
    }
  }
  return best;
}

}  // namespace inkshape::viewer
