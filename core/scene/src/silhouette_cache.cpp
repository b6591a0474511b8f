#include "inkshape/core/scene/silhouette_cache.h"

#include <vector>

namespace inkshape::core {

const Silhouette& SilhouetteCache::of(const Scene& scene, PartId id, const View& view) {
  if (!(view == view_)) {
    entries_.clear();
    view_ = view;
  }
  const Part& part = scene.part(id);
  const Eigen::Isometry3d world = scene.world_transform(id);
  auto it = entries_.find(id);
  if (it != entries_.end() && same_shape(it->second.shape, part.shape) && it->second.world == world.matrix())
    return it->second.silhouette;
  const PixelBox box = projected_bounds(part.mesh(), view, world);
  Entry e{part.shape, world.matrix(), rasterize_silhouette(part.mesh(), view, &box, world)};
  if (it != entries_.end()) {
    it->second = std::move(e);
  } else {
    it = entries_.emplace(id, std::move(e)).first;
  }
  return it->second.silhouette;
}

void SilhouetteCache::forget_missing(const Scene& scene) {
  std::vector<PartId> gone;
  for (const auto& [id, entry] : entries_)
    if (!scene.contains(id)) gone.push_back(id);
  for (PartId id : gone) entries_.erase(id);
}

}  // namespace inkshape::core
