#pragma once

#include <vector>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/implicit/centre_selection.h"

namespace inkshape::core {

struct MergeOptions {
  double plus_offset = 0.05;    // plus points along the sampled normals (seed §4.3.1's 0.05)
  double sample_spacing = 2.0;  // surface samples this many polygonizer cells apart
  CentreSelectionOptions selection;
  double sigma = 0.8;     // guided merge: region of influence (seed §4.3.3)
  double delta = 0.0;     // guided merge: the seed's delta_1, delta_2
  double snap_px = 40.0;  // guidance stroke ends must start this close to a silhouette
  /// The merged blob is polygonized at the largest part's cell, but fine enough that the smallest
  /// keeps this many cells across its width (the seed's "details of the small one may disappear",
  /// §4.5, without paying the small part's cell over the whole merged surface).
  double min_cells_small = 3.0;
  /// ... but never finer than the largest part's width over this: a part far narrower than the
  /// others (a sliver of a stroke) would otherwise set a cell that makes the merged surface
  /// millions of cells (seconds, hundreds of MB; found by fuzzing, docs/fuzzing.md). Such a part
  /// keeps fewer than min_cells_small cells and may vanish, as the seed allows small details to.
  double max_width_ratio = 4.0;
  /// The remesher starts from the coarse polygonization when that has the merged surface's
  /// topology, and gives it up past this many triangles: a sizing that asks for more there has
  /// met what the coarse lattice missed.
  std::size_t coarse_start_max_triangles = 60'000;
};

/// The width whose polygonizer cell a merge of blobs of these widths uses (see min_cells_small).
double merged_width(const std::vector<double>& widths, const BlobOptions& blobs, const MergeOptions& options);

/// A merged blob (world coordinates) and what its fit did, for the report.
struct MergedBlob {
  Blob blob;
  std::size_t candidates = 0;  // sampled constraints before centre selection
  std::size_t centres = 0;     // in the fitted surface
  double max_error = 0.0;      // accepted surface error, world units
};

/// Automatic merge of two or more blobs given in world coordinates (seed §4.3.3 after Barthe et
/// al.): each surface is sampled into zero and plus points; those of a blob that lie inside any
/// other (f_other < 0) are dropped; the rest are fitted (greedy centre selection) and
/// polygonized. Throws InvalidOperation for fewer than two blobs or when nothing is left of them
/// outside each other, NumericalFailure when the fit fails.
MergedBlob merge_blobs(const std::vector<Blob>& blobs, const BlobOptions& options, const MergeOptions& merge);

/// The end of every merge: fit the candidate constraints (greedy centre selection; `pairs[i]` is
/// constraint i's zero/plus partner or -1) and polygonize at `width`'s cell. Throws
/// NumericalFailure when the fit fails.
MergedBlob fit_merged_blob(const std::vector<Constraint>& candidates, const std::vector<int>& pairs, double width,
                           const BlobOptions& options, const MergeOptions& merge);

}  // namespace inkshape::core
