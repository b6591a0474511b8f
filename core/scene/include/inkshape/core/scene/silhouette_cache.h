#pragma once

#include <cstddef>
#include <map>
#include <memory>

#include <Eigen/Core>

#include "inkshape/core/geometry/silhouette.h"
#include "inkshape/core/scene/scene.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// The silhouettes of a scene's parts in one view, kept between parent searches: seed §4.3.2
/// renders every part again for every new blob, which made the 50th stroke of a pile wait for
/// 50 rasterizations. A part's silhouette is made again only when its shape or its place in the
/// world changed; another view starts afresh. Not thread-safe: one per session.
class SilhouetteCache {
 public:
  /// The part's silhouette in `view` (its window the part's projected bounds). Throws
  /// InvalidOperation for an id not in the scene.
  const Silhouette& of(const Scene& scene, PartId id, const View& view);
  /// Drops the parts no longer in the scene.
  void forget_missing(const Scene& scene);
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::weak_ptr<const PartShape> shape;  // same_shape (part.h) tells whether it is still the part's
    Eigen::Matrix4d world;
    Silhouette silhouette;
  };
  View view_;
  std::map<PartId, Entry> entries_;
};

}  // namespace inkshape::core
