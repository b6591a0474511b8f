#include "inkshape/core/merge.h"

#include <algorithm>
#include <set>

#include "inkshape/core/errors.h"
#include "merged_part.h"

namespace inkshape::core {

double merged_width(const std::vector<double>& widths, const BlobOptions& blobs, const MergeOptions& o) {
  const double w_max = *std::max_element(widths.begin(), widths.end());
  const double w_min = *std::min_element(widths.begin(), widths.end());
  return std::min(w_max, w_min * blobs.cells_per_width / o.min_cells_small);
}

// seed §4.3.3, "Automatic Merging".
MergeReport merge_parts(Scene& scene, const std::vector<PartId>& parts, const BlobOptions& blobs, const MergeOptions& o,
                        const View& view, const HierarchyOptions& hierarchy) {
  if (std::set<PartId>(parts.begin(), parts.end()).size() != parts.size())
    throw InvalidOperation("a part cannot be merged with itself");
  if (parts.size() < 2) throw InvalidOperation("a merge needs at least two parts");
  std::vector<VariationalImplicit> surfaces;
  std::vector<Mesh> meshes;
  std::vector<double> widths;
  for (PartId id : parts) {
    surfaces.push_back(scene.world_surface(id));  // throws for unknown ids
    meshes.push_back(scene.world_mesh(id));
    widths.push_back(scene.part(id).width);
  }
  const double width = merged_width(widths, blobs, o);
  const double spacing = o.sample_spacing * blob_cell_size(width, blobs);
  std::vector<Constraint> candidates;
  std::vector<int> pairs;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    auto outside_others = [&](const Eigen::Vector3d& v) {
      for (std::size_t j = 0; j < parts.size(); ++j)
        if (j != i && surfaces[j].value(v) < 0.0) return false;
      return true;
    };
    sample_surface_constraints(meshes[i], spacing, o.plus_offset, outside_others, candidates, pairs);
  }
  if (candidates.size() < 8) throw InvalidOperation("nothing is left of the parts outside each other");
  return detail::fit_and_install_merge(scene, parts, candidates, pairs, width, blobs, o, view, hierarchy, "merge");
}

std::vector<SilhouettePoint> contour_generator(const Mesh& m, const View& view) {
  const Eigen::Vector3d eye = view.toward_eye();
  std::vector<SilhouettePoint> out;
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      const double da = m.normals[a].dot(eye), db = m.normals[b].dot(eye);
      if ((da < 0) == (db < 0) || !seen.insert({a, b}).second) continue;
      const double s = da / (da - db);
      out.push_back({m.positions[a] + s * (m.positions[b] - m.positions[a]),
                     (m.normals[a] + s * (m.normals[b] - m.normals[a])).normalized()});
    }
  return out;
}

}  // namespace inkshape::core
