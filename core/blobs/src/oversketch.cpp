#include "inkshape/core/blobs/oversketch.h"

#include <algorithm>

#include "inkshape/core/geometry/contour_generator.h"
#include "inkshape/core/sketch/errors.h"

#include "stroke_projection.h"

namespace inkshape::core {

// seed §4.3.4.
OversketchedBlob oversketch_blob(const Blob& blob, const Stroke& target, const View& view, const BlobOptions& blobs,
                                 const OversketchOptions& o) {
  const Mesh& mesh = blob.mesh;
  const std::vector<SilhouettePoint> silhouette = contour_generator(mesh, view);
  const detail::ProjectedStroke path =
      detail::project_between_silhouettes(target, view, silhouette, silhouette, o.snap_px, blobs.inflation.resample_px);

  // The source stroke: the silhouette point nearest (in the image) each target point.
  std::vector<Eigen::Vector3d> source;
  std::vector<Eigen::Vector3d> source_normals;
  for (const Eigen::Vector3d& p : path.points) {
    const SilhouettePoint* best = detail::nearest_in_image(silhouette, view, view.world_to_canvas(p).head<2>()).first;
    source.push_back(best->position);
    source_normals.push_back(best->normal);
  }
  auto outside_influence = [&](const Eigen::Vector3d& v) {
    for (const Eigen::Vector3d& s : source)
      if ((v - s).squaredNorm() < o.tau * o.tau) return false;
    return true;
  };
  const double spacing = o.sample_spacing * blob_cell_size(blob.width, blobs);
  std::vector<Constraint> candidates;
  std::vector<int> pairs;
  std::vector<Constraint> all;
  std::vector<int> all_pairs;
  sample_surface_constraints(
      mesh, spacing, o.plus_offset, [](const Eigen::Vector3d&) { return true; }, all, all_pairs);
  sample_surface_constraints(mesh, spacing, o.plus_offset, outside_influence, candidates, pairs);
  OversketchedBlob report;
  report.removed_constraints = all.size() - candidates.size();
  // The target: zero points, plus points along the stroke's normal in the image plane, on the
  // side the source silhouette's normal faces.
  const Eigen::Vector3d eye = view.toward_eye();
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const Eigen::Vector3d tangent =
        (path.points[std::min(i + 1, path.points.size() - 1)] - path.points[i > 0 ? i - 1 : 0]).normalized();
    Eigen::Vector3d n = eye.cross(tangent).normalized();
    if (n.dot(source_normals[i]) < 0) n = -n;
    candidates.push_back({path.points[i], 0.0});
    candidates.push_back({path.points[i] + o.plus_offset * n, 1.0});
    pairs.push_back(-1);
    pairs.push_back(-1);
    report.added_constraints += 2;
  }
  CentreSelection fit = select_centres(candidates, pairs, o.selection);
  report.centres = fit.surface.centre_count();
  report.max_error = fit.max_error;
  report.blob = polygonize_blob(std::move(fit.surface), blob.width, blobs);
  return report;
}

}  // namespace inkshape::core
