#pragma once

#include <vector>

#include "inkshape/core/blob.h"
#include "inkshape/core/merge.h"
#include "inkshape/core/hierarchy.h"
#include "inkshape/core/scene.h"

namespace inkshape::core::detail {

/// Puts a merged blob (world coordinates) into the scene in place of `replaced` (seed §4.3.3):
/// it takes the first part's parent (or, for a root, the parent inferred by overlap), adopts the
/// children of every replaced part, and the replaced parts are removed. Returns its id.
PartId install_merged_blob(Scene& scene, const std::vector<PartId>& replaced, Blob merged, const View& view,
                           const HierarchyOptions& hierarchy, const std::string& origin);

/// The end of every merge: fit the candidate constraints (greedy centre selection), polygonize
/// at `width`'s cell, and install the result in place of `replaced`.
MergeReport fit_and_install_merge(Scene& scene, const std::vector<PartId>& replaced, const std::vector<Constraint>& candidates,
                                  const std::vector<int>& pairs, double width, const BlobOptions& blobs,
                                  const MergeOptions& options, const View& view, const HierarchyOptions& hierarchy,
                                  const std::string& origin);

}  // namespace inkshape::core::detail
