#include "merged_part.h"

#include <algorithm>

namespace inkshape::core::detail {

PartId install_merged_blob(Scene& scene, const std::vector<PartId>& replaced, Blob merged, const View& view,
                           const HierarchyOptions& hierarchy, const std::string& origin) {
  const Part& first = scene.part(replaced.front());
  PartId parent = first.parent;
  const Eigen::Vector3d normal = scene.world_transform(first.id).linear() * first.symmetry_normal;
  std::string name = first.name;
  for (std::size_t i = 1; i < replaced.size(); ++i) name += "+" + scene.part(replaced[i]).name;
  // Children of the merged parts that are not merged themselves.
  std::vector<PartId> adopted;
  for (PartId id : replaced)
    for (PartId c : scene.part(id).children)
      if (std::find(replaced.begin(), replaced.end(), c) == replaced.end()) adopted.push_back(c);
  // A parent that is itself being merged away is not a parent.
  while (parent != kNoPart && std::find(replaced.begin(), replaced.end(), parent) != replaced.end()) parent = scene.part(parent).parent;

  const Eigen::Vector3d c = centre_of_mass(merged.mesh);
  Part p;
  p.name = name;
  p.surface = merged.surface.translated(-c);
  p.width = merged.width;
  p.mesh = merged.mesh.transformed(Eigen::Isometry3d(Eigen::Translation3d(-c)));
  p.symmetry_normal = normal;
  p.origin = origin;
  const Mesh world_mesh = merged.mesh;
  for (PartId id : replaced) {
    for (PartId ch : std::vector<PartId>(scene.part(id).children)) scene.reparent(ch, kNoPart);
  }
  for (PartId id : replaced) scene.remove(id);
  if (parent == kNoPart) {
    // The merged blob's own future children cannot be its parent.
    std::vector<PartId> excluded;
    for (PartId ch : adopted)
      for (PartId d : scene.subtree(ch)) excluded.push_back(d);
    double best = 0.0;
    for (const auto& [candidate, ratio] : choose_parent(scene, world_mesh, view, hierarchy).candidates)
      if (ratio >= hierarchy.min_overlap && ratio > best &&
          std::find(excluded.begin(), excluded.end(), candidate) == excluded.end()) {
        best = ratio;
        parent = candidate;
      }
  }
  const PartId id = scene.add(std::move(p), Eigen::Isometry3d(Eigen::Translation3d(c)), parent);
  for (PartId ch : adopted)
    if (scene.contains(ch) && ch != id) scene.reparent(ch, id);
  return id;
}

MergeReport fit_and_install_merge(Scene& scene, const std::vector<PartId>& replaced, const std::vector<Constraint>& candidates,
                                  const std::vector<int>& pairs, double width, const BlobOptions& blobs,
                                  const MergeOptions& options, const View& view, const HierarchyOptions& hierarchy,
                                  const std::string& origin) {
  CentreSelection fit = select_centres(candidates, pairs, options.selection);
  MergeReport report;
  report.candidates = fit.candidates;
  report.centres = fit.surface.centre_count();
  report.max_error = fit.max_error;
  Blob merged = polygonize_blob(std::move(fit.surface), width, blobs);
  report.merged = install_merged_blob(scene, replaced, std::move(merged), view, hierarchy, origin);
  return report;
}

}  // namespace inkshape::core::detail
