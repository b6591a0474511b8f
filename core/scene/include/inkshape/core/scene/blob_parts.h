#pragma once

#include <string>
#include <vector>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/blobs/guided_merge.h"
#include "inkshape/core/blobs/merge.h"
#include "inkshape/core/blobs/oversketch.h"
#include "inkshape/core/scene/hierarchy.h"
#include "inkshape/core/scene/scene.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// A blob part's blob in world coordinates (seed §4.2: its surface moved, not refitted). Throws
/// InvalidOperation for an unknown id or a part that is not a blob.
Blob world_blob(const Scene& scene, PartId id);

/// Adds an inflated blob (world coordinates) as a root part whose frame sits at the blob's centre
/// of mass (the rotation pivot of seed §4.1), axes aligned with the world. Its symmetry plane is
/// the plane it was drawn on (normal toward the eye of `view`).
PartId add_blob(Scene& scene, Blob blob, const View& view, std::string name);

/// What a merge of parts did, for the report.
struct MergeReport {
  PartId merged = kNoPart;
  std::size_t candidates = 0;  // sampled constraints before centre selection
  std::size_t centres = 0;     // in the fitted surface
  double max_error = 0.0;      // accepted surface error, world units
};

/// Automatic merge of two or more blob parts (seed §4.3.3, merge_blobs). The merged part takes
/// the first part's place in the hierarchy (for a root, the parent inferred by overlap) and
/// adopts every merged part's children. Throws InvalidOperation for fewer than two distinct
/// parts, a part merged with itself, an unknown part or one that is not a blob;
/// NumericalFailure when the fit fails.
MergeReport merge_parts(Scene& scene, const std::vector<PartId>& parts, const BlobOptions& blobs,
                        const MergeOptions& options, const View& view, const HierarchyOptions& hierarchy);

/// Merge of two blob parts along a guidance stroke (seed §4.3.3, merge_blobs_guided), installed
/// as merge_parts installs its result. Throws as merge_parts and merge_blobs_guided do.
MergeReport merge_parts_guided(Scene& scene, PartId first, PartId second, const Stroke& guide, const View& view,
                               const BlobOptions& blobs, const MergeOptions& options,
                               const HierarchyOptions& hierarchy);

/// What an over-sketch of a part did.
struct OversketchReport {
  std::size_t removed_constraints = 0;
  std::size_t added_constraints = 0;
  std::size_t centres = 0;
  double max_error = 0.0;
};

/// Over-sketching of a blob part (seed §4.3.4, oversketch_blob): refitted in place (same id,
/// transform and children). Throws InvalidOperation for an unknown part, one that is not a blob,
/// or a target far from its silhouette; NumericalFailure when the fit fails.
OversketchReport oversketch_part(Scene& scene, PartId id, const Stroke& target, const View& view,
                                 const BlobOptions& blobs, const OversketchOptions& options);

}  // namespace inkshape::core
