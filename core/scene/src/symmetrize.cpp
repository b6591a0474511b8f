#include "inkshape/core/scene/symmetrize.h"

#include <algorithm>
#include <map>
#include <variant>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

Mesh mirrored(const Mesh& m, const Eigen::Matrix3d& reflect) {
  Mesh out = m;
  for (Eigen::Vector3d& p : out.positions) p = reflect * p;
  for (Eigen::Vector3d& n : out.normals) n = reflect * n;
  for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

PartPayload mirrored(const BlobPayload& blob, const Eigen::Matrix3d& reflect) {
  return BlobPayload{blob.surface.rotated(reflect), blob.width};  // any orthogonal map works (seed §4.2)
}

/// A contour surface's mirror keeps the drawing it was inferred from: its mesh is the reflection,
/// which no drawing in the sketching view produces.
PartPayload mirrored(const ContourPayload& contour, const Eigen::Matrix3d&) { return contour; }

/// A curve's mirror is its points reflected; the view it was drawn in stays (a mirrored camera is
/// no camera), so a redraw of the mirror starts from the original's sight lines reflected back.
PartPayload mirrored(const CurvePayload& curve, const Eigen::Matrix3d& reflect) {
  CurvePayload out = curve;
  for (Eigen::Vector3d& p : out.points) p = reflect * p;
  return out;
}

/// The size below which a child's offset from the plane counts as lying on it: 5 % of a blob's
/// width, or of the half-extent of another part's mesh.
double on_plane_tolerance(const Part& part) {
  if (const BlobPayload* blob = part.blob()) return 0.05 * std::max(blob->width, 1e-9);
  const auto [lo, hi] = part.mesh().bounds();
  return 0.05 * std::max(0.5 * (hi - lo).minCoeff(), 1e-9);
}

}  // namespace

std::vector<PartId> symmetrize(Scene& scene, PartId parent_id) {
  const Part& parent = scene.part(parent_id);
  if (parent.children.empty())
    throw InvalidOperation("part " + std::to_string(parent_id) + " has no children to mirror");
  // (Children are checked below; none off the plane is an error too.)
  const Eigen::Vector3d n = parent.symmetry_normal.normalized();
  const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();

  std::vector<PartId> created;
  const std::vector<PartId> children = parent.children;
  for (PartId child : children) {
    // A child centred on the plane is its own mirror image (a head or a tail drawn on the body's
    // plane): copying it would only stack a duplicate on it.
    const Eigen::Vector3d offset = scene.part(child).local.translation();
    if (std::abs(offset.dot(n)) <= on_plane_tolerance(scene.part(child))) continue;
    std::map<PartId, PartId> copy_of;  // original -> mirror
    for (PartId id : scene.subtree(child)) {
      const Part& original = scene.part(id);
      Part copy = original;
      copy.name = original.name + " (mirror)";
      copy.origin = "symmetrize";
      copy.shape =
          make_shape(mirrored(original.mesh(), m),
                     std::visit([&](const auto& payload) { return mirrored(payload, m); }, original.shape->payload));
      copy.symmetry_normal = m * original.symmetry_normal;
      // Conjugating every transform of the subtree by M mirrors it about the parent's plane.
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      local.linear() = m * original.local.linear() * m;
      local.translation() = m * original.local.translation();
      const PartId new_parent = id == child ? parent_id : copy_of.at(original.parent);
      const Eigen::Isometry3d world = scene.world_transform(new_parent) * local;
      copy_of[id] = scene.add(std::move(copy), world, new_parent);
      if (id == child) created.push_back(copy_of[id]);
    }
  }
  if (created.empty())
    throw InvalidOperation("every child of part " + std::to_string(parent_id) +
                           " lies on its plane of symmetry: move some off it first (seed Figure 4.2d)");
  return created;
}

}  // namespace inkshape::core
