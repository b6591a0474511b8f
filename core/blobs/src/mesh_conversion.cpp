#include "inkshape/core/blobs/mesh_conversion.h"

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

// seed §4.2: "take the points of that mesh as zero points ... and the endpoints of mesh normals as
// plus-points".
MergedBlob blob_from_mesh(const Mesh& mesh, double width, const BlobOptions& options, const MergeOptions& merge) {
  if (!(width > 0)) throw InvalidInput("a blob needs a positive width");
  std::vector<Constraint> candidates;
  std::vector<int> pairs;
  const double spacing = merge.sample_spacing * blob_cell_size(width, options);
  sample_surface_constraints(
      mesh, spacing, merge.plus_offset, [](const Eigen::Vector3d&) { return true; }, candidates, pairs);
  if (candidates.size() < 8) throw InvalidInput("the mesh is too small to become a blob");
  return fit_merged_blob(candidates, pairs, width, options, merge);
}

}  // namespace inkshape::core
