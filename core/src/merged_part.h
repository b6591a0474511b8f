#pragma once

#include <vector>

#include "inkshape/core/blob.h"
#include "inkshape/core/hierarchy.h"
#include "inkshape/core/scene.h"

namespace inkshape::core::detail {

/// Puts a merged blob (world coordinates) into the scene in place of `replaced` (seed §4.3.3):
/// it takes the first part's parent (or, for a root, the parent inferred by overlap), adopts the
/// children of every replaced part, and the replaced parts are removed. Returns its id.
PartId install_merged_blob(Scene& scene, const std::vector<PartId>& replaced, Blob merged, const View& view,
                           const HierarchyOptions& hierarchy, const std::string& origin);

}  // namespace inkshape::core::detail
