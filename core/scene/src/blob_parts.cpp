#include "inkshape/core/scene/blob_parts.h"

#include <algorithm>
#include <set>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

const BlobPayload& blob_payload(const Scene& scene, PartId id) {
  const BlobPayload* blob = scene.part(id).blob();  // throws for unknown ids
  if (!blob) throw InvalidOperation("part " + std::to_string(id) + " is not a blob");
  return *blob;
}

/// A part of a blob given in world coordinates, with its frame at the blob's centre of mass.
Part blob_part(const Blob& world, std::string name, const Eigen::Vector3d& symmetry_normal, std::string origin,
               Eigen::Vector3d& centre) {
  centre = centre_of_mass(world.mesh);
  const Eigen::Isometry3d to_local(Eigen::Translation3d(-centre));
  Part p;
  p.name = std::move(name);
  p.shape = make_shape(world.mesh.transformed(to_local), BlobPayload{world.surface.translated(-centre), world.width});
  p.symmetry_normal = symmetry_normal;
  p.origin = std::move(origin);
  return p;
}

/// The parent a merged blob gets when the first merged part was a root: the part it overlaps
/// most, other than its own future children (seed §4.3.2).
PartId inferred_parent(const Scene& scene, const Mesh& world_mesh, const std::vector<PartId>& adopted, const View& view,
                       const HierarchyOptions& hierarchy) {
  std::set<PartId> excluded;
  for (PartId ch : adopted)
    for (PartId d : scene.subtree(ch)) excluded.insert(d);
  PartId parent = kNoPart;
  double best = 0.0;
  for (const auto& [candidate, ratio] : choose_parent(scene, world_mesh, view, hierarchy).candidates)
    if (ratio >= hierarchy.min_overlap && ratio > best && !excluded.count(candidate)) {
      best = ratio;
      parent = candidate;
    }
  return parent;
}

/// Puts a merged blob (world coordinates) into the scene in place of `replaced` (seed §4.3.3):
/// it takes the first part's parent (or, for a root, the parent inferred by overlap), adopts the
/// children of every replaced part, and the replaced parts are removed. Returns its id.
PartId install_merged_blob(Scene& scene, const std::vector<PartId>& replaced, const Blob& merged, const View& view,
                           const HierarchyOptions& hierarchy, const std::string& origin) {
  const Part& first = scene.part(replaced.front());
  PartId parent = first.parent;
  const Eigen::Vector3d normal = scene.world_transform(first.id).linear() * first.symmetry_normal;
  std::string name = first.name;
  for (std::size_t i = 1; i < replaced.size(); ++i) name += "+" + scene.part(replaced[i]).name;
  auto is_replaced = [&](PartId id) { return std::find(replaced.begin(), replaced.end(), id) != replaced.end(); };
  // Children of the merged parts that are not merged themselves.
  std::vector<PartId> adopted;
  for (PartId id : replaced)
    for (PartId c : scene.part(id).children)
      if (!is_replaced(c)) adopted.push_back(c);
  // A parent that is itself being merged away is not a parent.
  while (parent != kNoPart && is_replaced(parent)) parent = scene.part(parent).parent;

  Eigen::Vector3d c;
  Part p = blob_part(merged, name, normal, origin, c);
  for (PartId id : replaced)
    for (PartId ch : std::vector<PartId>(scene.part(id).children)) scene.reparent(ch, kNoPart);
  for (PartId id : replaced) scene.remove(id);
  if (parent == kNoPart) parent = inferred_parent(scene, merged.mesh, adopted, view, hierarchy);
  const PartId id = scene.add(std::move(p), Eigen::Isometry3d(Eigen::Translation3d(c)), parent);
  for (PartId ch : adopted)
    if (scene.contains(ch) && ch != id) scene.reparent(ch, id);
  return id;
}

MergeReport report_of(const MergedBlob& merged, PartId id) {
  return {id, merged.candidates, merged.centres, merged.max_error};
}

}  // namespace

Blob world_blob(const Scene& scene, PartId id) {
  const BlobPayload& payload = blob_payload(scene, id);
  const Eigen::Isometry3d to_world = scene.world_transform(id);
  Blob b;
  b.surface = payload.surface.transformed(to_world);
  b.width = payload.width;
  b.mesh = scene.part(id).mesh().transformed(to_world);
  return b;
}

PartId add_blob(Scene& scene, Blob blob, const View& view, std::string name) {
  Eigen::Vector3d c;
  Part p = blob_part(blob, std::move(name), view.toward_eye(), "inflate", c);
  return scene.add(std::move(p), Eigen::Isometry3d(Eigen::Translation3d(c)));
}

MergeReport merge_parts(Scene& scene, const std::vector<PartId>& parts, const BlobOptions& blobs, const MergeOptions& o,
                        const View& view, const HierarchyOptions& hierarchy) {
  if (std::set<PartId>(parts.begin(), parts.end()).size() != parts.size())
    throw InvalidOperation("a part cannot be merged with itself");
  if (parts.size() < 2) throw InvalidOperation("a merge needs at least two parts");
  std::vector<Blob> world;
  for (PartId id : parts) world.push_back(world_blob(scene, id));
  const MergedBlob merged = merge_blobs(world, blobs, o);
  return report_of(merged, install_merged_blob(scene, parts, merged.blob, view, hierarchy, "merge"));
}

MergeReport merge_parts_guided(Scene& scene, PartId first, PartId second, const Stroke& guide, const View& view,
                               const BlobOptions& blobs, const MergeOptions& o, const HierarchyOptions& hierarchy) {
  if (first == second) throw InvalidOperation("a part cannot be merged with itself");
  GuidedMergeInput in{world_blob(scene, first), world_blob(scene, second), scene.world_transform(first).translation(),
                      scene.world_transform(second).translation()};
  const MergedBlob merged = merge_blobs_guided(in, guide, view, blobs, o);
  return report_of(merged, install_merged_blob(scene, {first, second}, merged.blob, view, hierarchy, "merge_guided"));
}

OversketchReport oversketch_part(Scene& scene, PartId id, const Stroke& target, const View& view,
                                 const BlobOptions& blobs, const OversketchOptions& o) {
  const OversketchedBlob result = oversketch_blob(world_blob(scene, id), target, view, blobs, o);
  // Back into the part's frame: same id, transform and children.
  const Eigen::Isometry3d to_local = scene.world_transform(id).inverse();
  Part& edited = scene.edit(id);
  edited.shape = make_shape(result.blob.mesh.transformed(to_local),
                            BlobPayload{result.blob.surface.transformed(to_local), result.blob.width});
  edited.origin = "oversketch";
  return {result.removed_constraints, result.added_constraints, result.centres, result.max_error};
}

}  // namespace inkshape::core
