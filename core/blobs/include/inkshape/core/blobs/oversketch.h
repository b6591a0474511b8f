#pragma once

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/implicit/centre_selection.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

struct OversketchOptions {
  double tau = 0.8;       // region of influence, world units (seed §4.3.4)
  double snap_px = 40.0;  // the target's ends must lie this close to the silhouette
  double plus_offset = 0.05;
  double sample_spacing = 1.0;  // surface samples this many polygonizer cells apart
  CentreSelectionOptions selection;
};

/// The over-sketched blob (world coordinates) and what the refit did.
struct OversketchedBlob {
  Blob blob;
  std::size_t removed_constraints = 0;
  std::size_t added_constraints = 0;
  std::size_t centres = 0;
  double max_error = 0.0;
};

/// Over-sketching (seed §4.3.4) of a blob given in world coordinates: the target stroke, drawn
/// near its silhouette in `view`, becomes a planar 3D curve between the silhouette points S and
/// E nearest its ends; the source stroke is the nearest silhouette point of each target point;
/// surface samples within tau of the source are replaced by the target's zero points, with plus
/// points along its normal in the image plane; the blob is refitted and polygonized at its own
/// width. Throws InvalidOperation when the target's ends are far from the silhouette,
/// NumericalFailure when the fit fails.
OversketchedBlob oversketch_blob(const Blob& blob, const Stroke& target, const View& view, const BlobOptions& options,
                                 const OversketchOptions& oversketch);

}  // namespace inkshape::core
