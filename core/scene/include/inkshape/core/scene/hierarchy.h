#pragma once

#include <utility>
#include <vector>

#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/scene/scene.h"
#include "inkshape/core/scene/silhouette_cache.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

struct HierarchyOptions {
  /// A part becomes the parent only when at least this fraction of the new blob's projection
  /// overlaps it (seed §4.3.2 leaves the threshold open).
  double min_overlap = 0.1;
  /// When no part overlaps enough, a blob drawn within this distance (canvas px) of a part still
  /// attaches to the nearest such part: people draw a head just next to a body, not over it
  /// (the bundled animal's head is 11 px from its body). Same spirit as the seed's 12 px tee
  /// tolerance (§3.4.2). 0 disables it.
  double touch_px = 16.0;
};

/// The parent seed §4.3.2 infers for a new blob, with every candidate's overlap ratio (for the
/// "flash" and the report).
struct ParentChoice {
  PartId parent = kNoPart;
  double ratio = 0.0;
  std::vector<std::pair<PartId, double>> candidates;  // every part with a non-zero overlap
  bool by_proximity = false;                          // chosen by touch_px, not by overlap
};

/// Seed §4.3.2: rasterizes the new blob's and every existing part's projection in `view`, and
/// picks the part with the largest overlap ratio (overlap / new blob's area) above the threshold;
/// failing that, the part with the largest overlap of the new blob grown by touch_px. With a
/// cache, the parts' silhouettes come from it (the same choice, without rasterizing every part
/// for every new blob).
ParentChoice choose_parent(const Scene& scene, const Mesh& new_blob_world, const View& view,
                           const HierarchyOptions& options = {}, SilhouetteCache* cache = nullptr);

}  // namespace inkshape::core
