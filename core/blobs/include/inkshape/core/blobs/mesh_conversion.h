#pragma once

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/blobs/merge.h"
#include "inkshape/core/geometry/mesh.h"

namespace inkshape::core {

/// A closed mesh as a blob (seed §4.2, after Turk and O'Brien): its vertices, sampled about
/// `merge.sample_spacing` polygonizer cells apart, are zero points and the ends of their normals
/// plus points; the greedy centre selection fits them and the surface is polygonized at the cell
/// of `width` (world units). How a generalized cylinder (seed §5.1.3) joins the blob scene. Throws
/// InvalidInput for a mesh too small to sample, NumericalFailure when the fit fails.
MergedBlob blob_from_mesh(const Mesh& mesh, double width, const BlobOptions& options, const MergeOptions& merge = {});

}  // namespace inkshape::core
