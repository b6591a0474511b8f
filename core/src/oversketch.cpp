#include "inkshape/core/oversketch.h"

#include <algorithm>

#include "inkshape/core/errors.h"
#include "stroke_projection.h"

namespace inkshape::core {

// seed §4.3.4.
OversketchReport oversketch_part(Scene& scene, PartId id, const Stroke& target, const View& view, const BlobOptions& blobs,
                                 const OversketchOptions& o) {
  const Part& part = scene.part(id);
  const Eigen::Isometry3d to_world = scene.world_transform(id);
  const Mesh mesh = part.mesh.transformed(to_world);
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
  const double spacing = o.sample_spacing * blob_cell_size(part.width, blobs);
  std::vector<Constraint> candidates;
  std::vector<int> pairs;
  std::vector<Constraint> all;
  std::vector<int> all_pairs;
  sample_surface_constraints(mesh, spacing, o.plus_offset, [](const Eigen::Vector3d&) { return true; }, all, all_pairs);
  sample_surface_constraints(mesh, spacing, o.plus_offset, outside_influence, candidates, pairs);
  OversketchReport report;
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
  Blob blob = polygonize_blob(std::move(fit.surface), part.width, blobs);
  // Back into the part's frame: same id, transform and children.
  const Eigen::Isometry3d to_local = to_world.inverse();
  Part& edited = scene.edit(id);
  edited.surface = blob.surface.transformed(to_local);
  edited.mesh = blob.mesh.transformed(to_local);
  edited.origin = "oversketch";
  return report;
}

}  // namespace inkshape::core
