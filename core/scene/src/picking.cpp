#include "inkshape/core/scene/picking.h"

#include <cmath>
#include <limits>

#include "inkshape/core/geometry/silhouette.h"

namespace inkshape::core {

PartId part_at(const Scene& scene, const View& view, double x_px, double y_px) {
  const int x = static_cast<int>(std::floor(x_px)), y = static_cast<int>(std::floor(y_px));
  const PixelBox box{x, y, x, y};
  PartId best = kNoPart;
  double best_depth = -std::numeric_limits<double>::infinity();
  for (PartId id : scene.ids()) {
    const Mesh& m = scene.part(id).mesh();
    const Eigen::Isometry3d to_world = scene.world_transform(id);
    if (!rasterize_silhouette(m, view, &box, to_world).at(x, y)) continue;
    // Depth toward the eye of the part's surface here: its nearest vertices in the image.
    double depth = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : m.positions) {
      const Eigen::Vector3d c = view.world_to_canvas(to_world * p);
      if (std::abs(c.x() - x_px) < 4 && std::abs(c.y() - y_px) < 4) depth = std::max(depth, c.z());
    }
    if (best == kNoPart || depth > best_depth) {
      best = id;
      best_depth = depth;
    }
  }
  return best;
}

}  // namespace inkshape::core
