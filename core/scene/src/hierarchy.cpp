#include "inkshape/core/scene/hierarchy.h"

#include <algorithm>
#include <cmath>

#include "inkshape/core/geometry/silhouette.h"

namespace inkshape::core {

ParentChoice choose_parent(const Scene& scene, const Mesh& new_blob_world, const View& view,
                           const HierarchyOptions& o) {
  ParentChoice choice;
  if (scene.size() == 0) return choice;
  const Silhouette mine = rasterize_silhouette(new_blob_world, view);
  const std::size_t area = mine.area();
  if (area == 0) return choice;
  const int margin = static_cast<int>(std::ceil(std::max(0.0, o.touch_px))) + 1;
  const PixelBox box{mine.x0 - margin, mine.y0 - margin, mine.x1 + margin, mine.y1 + margin};
  std::vector<std::pair<PartId, Silhouette>> others;
  for (PartId id : scene.ids()) {
    const Part& part = scene.part(id);
    const Eigen::Isometry3d to_world = scene.world_transform(id);
    // Parts whose projected bounds miss the box cannot overlap: skip their rasterization.
    const auto [lo, hi] = part.mesh().bounds();
    double px0 = 1e300, py0 = 1e300, px1 = -1e300, py1 = -1e300;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
      const Eigen::Vector3d c = view.world_to_canvas(to_world * corner);
      px0 = std::min(px0, c.x()), py0 = std::min(py0, c.y()), px1 = std::max(px1, c.x()), py1 = std::max(py1, c.y());
    }
    if (px1 < box.x0 || px0 > box.x1 + 1 || py1 < box.y0 || py0 > box.y1 + 1) {
      others.emplace_back(id, Silhouette{});
      continue;
    }
    Silhouette theirs = rasterize_silhouette(part.mesh(), view, &box, to_world);
    const double ratio = static_cast<double>(overlap_area(mine, theirs)) / static_cast<double>(area);
    if (ratio > 0.0) choice.candidates.emplace_back(id, ratio);
    if (ratio >= o.min_overlap && ratio > choice.ratio) {
      choice.ratio = ratio;
      choice.parent = id;
    }
    others.emplace_back(id, std::move(theirs));
  }
  if (choice.parent != kNoPart || o.touch_px <= 0) return choice;
  const Silhouette grown = dilate(mine, static_cast<int>(std::lround(o.touch_px)));
  std::size_t best = 0;
  for (const auto& [id, theirs] : others)
    if (const std::size_t n = overlap_area(grown, theirs); n > best) {
      best = n;
      choice.parent = id;
      choice.by_proximity = true;
      choice.ratio = static_cast<double>(overlap_area(mine, theirs)) / static_cast<double>(area);
    }
  return choice;
}

}  // namespace inkshape::core
