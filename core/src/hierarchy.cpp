#include "inkshape/core/hierarchy.h"

#include <cmath>

#include "inkshape/core/silhouette.h"

namespace inkshape::core {

ParentChoice choose_parent(const Scene& scene, const Mesh& new_blob_world, const View& view, const HierarchyOptions& o) {
  ParentChoice choice;
  const Silhouette mine = rasterize_silhouette(new_blob_world, view);
  const std::size_t area = mine.area();
  if (area == 0) return choice;
  const int margin = static_cast<int>(std::ceil(std::max(0.0, o.touch_px))) + 1;
  const PixelBox box{mine.x0 - margin, mine.y0 - margin, mine.x1 + margin, mine.y1 + margin};
  std::vector<std::pair<PartId, Silhouette>> others;
  for (PartId id : scene.ids()) {
    Silhouette theirs = rasterize_silhouette(scene.world_mesh(id), view, &box);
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
