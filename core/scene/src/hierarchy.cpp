#include "inkshape/core/scene/hierarchy.h"

#include <algorithm>
#include <cmath>

#include "inkshape/core/geometry/silhouette.h"

namespace inkshape::core {

namespace {

/// A part's silhouette for the search within `box`: the cache's whole one (whose pixels outside
/// the box overlap nothing there), or rasterized clipped to the box into `own`; null when its
/// projected bounds miss the box (it cannot overlap), which spares that rasterization.
const Silhouette* their_silhouette(const Scene& scene, PartId id, const View& view, const PixelBox& box,
                                   SilhouetteCache* cache, std::vector<Silhouette>& own) {
  if (cache) return &cache->of(scene, id, view);
  const Part& part = scene.part(id);
  const Eigen::Isometry3d to_world = scene.world_transform(id);
  const PixelBox b = projected_bounds(part.mesh(), view, to_world);
  if (b.x1 < box.x0 || b.x0 > box.x1 || b.y1 < box.y0 || b.y0 > box.y1) return nullptr;
  own.push_back(rasterize_silhouette(part.mesh(), view, &box, to_world));
  return &own.back();
}

}  // namespace

ParentChoice choose_parent(const Scene& scene, const Mesh& new_blob_world, const View& view,
                           const HierarchyOptions& o, SilhouetteCache* cache) {
  ParentChoice choice;
  if (scene.size() == 0) return choice;
  const PixelBox own_bounds = projected_bounds(new_blob_world, view);
  const Silhouette mine = rasterize_silhouette(new_blob_world, view, &own_bounds);
  const std::size_t area = mine.area();
  if (area == 0) return choice;
  const int margin = static_cast<int>(std::ceil(std::max(0.0, o.touch_px))) + 1;
  const PixelBox box{mine.x0 - margin, mine.y0 - margin, mine.x1 + margin, mine.y1 + margin};
  if (cache) cache->forget_missing(scene);
  std::vector<Silhouette> own;
  own.reserve(scene.size());  // `others` points into it
  std::vector<std::pair<PartId, const Silhouette*>> others;
  for (PartId id : scene.ids()) {
    const Silhouette* theirs = their_silhouette(scene, id, view, box, cache, own);
    if (theirs == nullptr) continue;
    const double ratio = static_cast<double>(overlap_area(mine, *theirs)) / static_cast<double>(area);
    if (ratio > 0.0) choice.candidates.emplace_back(id, ratio);
    if (ratio >= o.min_overlap && ratio > choice.ratio) {
      choice.ratio = ratio;
      choice.parent = id;
    }
    others.emplace_back(id, theirs);
  }
  if (choice.parent != kNoPart || o.touch_px <= 0) return choice;
  const Silhouette grown = dilate(mine, static_cast<int>(std::lround(o.touch_px)));
  std::size_t best = 0;
  for (const auto& [id, theirs] : others)
    if (const std::size_t n = overlap_area(grown, *theirs); n > best) {
      best = n;
      choice.parent = id;
      choice.by_proximity = true;
      choice.ratio = static_cast<double>(overlap_area(mine, *theirs)) / static_cast<double>(area);
    }
  return choice;
}

}  // namespace inkshape::core
