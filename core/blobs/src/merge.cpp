#include "inkshape/core/blobs/merge.h"

#include <algorithm>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

double merged_width(const std::vector<double>& widths, const BlobOptions& blobs, const MergeOptions& o) {
  const double w_max = *std::max_element(widths.begin(), widths.end());
  const double w_min = *std::min_element(widths.begin(), widths.end());
  return std::max(w_max / o.max_width_ratio, std::min(w_max, w_min * blobs.cells_per_width / o.min_cells_small));
}

// seed §4.3.3, "Automatic Merging".
MergedBlob merge_blobs(const std::vector<Blob>& blobs, const BlobOptions& options, const MergeOptions& o) {
  if (blobs.size() < 2) throw InvalidOperation("a merge needs at least two parts");
  std::vector<double> widths;
  for (const Blob& b : blobs) widths.push_back(b.width);
  const double width = merged_width(widths, options, o);
  const double spacing = o.sample_spacing * blob_cell_size(width, options);
  std::vector<Constraint> candidates;
  std::vector<int> pairs;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    auto outside_others = [&](const Eigen::Vector3d& v) {
      for (std::size_t j = 0; j < blobs.size(); ++j)
        if (j != i && blobs[j].surface.value(v) < 0.0) return false;
      return true;
    };
    sample_surface_constraints(blobs[i].mesh, spacing, o.plus_offset, outside_others, candidates, pairs);
  }
  if (candidates.size() < 8) throw InvalidOperation("nothing is left of the parts outside each other");
  return fit_merged_blob(candidates, pairs, width, options, o);
}

MergedBlob fit_merged_blob(const std::vector<Constraint>& candidates, const std::vector<int>& pairs, double width,
                           const BlobOptions& options, const MergeOptions& o) {
  CentreSelection fit = select_centres(candidates, pairs, o.selection);
  MergedBlob merged;
  merged.candidates = fit.candidates;
  merged.centres = fit.surface.centre_count();
  merged.max_error = fit.max_error;
  // A merged surface can have necks and tails far thinner than its width, which a polygonization
  // as coarse as a single blob's can miss: it splits the part in two, joins two sheets by a
  // handle, or closes a small handle the surface has. The coarse start is kept when it is one
  // genus-0 piece that the remesher refines within coarse_start_max_triangles (a missed handle
  // makes the sizing ask for ever smaller edges); otherwise the remesher starts from twice the
  // resolution. Either way it iterates twice: where a merge's crease made many collapses meet, one
  // iteration leaves a few slivers.
  BlobOptions fine = options;
  fine.mesh.iterations = std::max(options.mesh.iterations, 2);
  if (options.mesh.remesh) {
    BlobOptions coarse = fine;
    coarse.mesh.max_triangles = std::min(options.mesh.max_triangles, o.coarse_start_max_triangles);
    Blob b = polygonize_blob(fit.surface, width, coarse);
    const MeshTopology t = mesh_topology(b.mesh);
    if (t.components == 1 && t.genus == 0 && !b.remesh_capped) {
      merged.blob = std::move(b);
      return merged;
    }
  }
  fine.mesh.polygonize_cells_per_width = std::max(options.mesh.polygonize_cells_per_width, 6.0);
  merged.blob = polygonize_blob(std::move(fit.surface), width, fine);
  return merged;
}

}  // namespace inkshape::core
