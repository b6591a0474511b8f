#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "inkshape/core/blob.h"
#include "inkshape/core/mesh.h"
#include "inkshape/core/variational_implicit.h"
#include "inkshape/core/view.h"

namespace inkshape::core {

using PartId = std::uint32_t;
inline constexpr PartId kNoPart = 0;  // ids start at 1 and are never reused

/// One node of the modelling hierarchy (seed §4.3.2, Figure 4.9): a blob with its transform
/// relative to its parent, its children, and the data it came from.
struct Part {
  PartId id = kNoPart;
  std::string name;
  PartId parent = kNoPart;
  std::vector<PartId> children;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // part frame -> parent frame (world for roots)
  VariationalImplicit surface;  // in the part frame
  double width = 0.0;           // world units; sets the polygonizer cell
  Mesh mesh;                    // in the part frame
  /// Normal of the plane (through the part's origin, in its frame) the part is symmetric about:
  /// an inflated blob is symmetric about the plane it was drawn on (seed §4.3.2, symmetrize).
  Eigen::Vector3d symmetry_normal = Eigen::Vector3d::UnitZ();
  std::string origin;           // what made it: inflate, merge, merge_guided, symmetrize, oversketch

  friend bool operator==(const Part& a, const Part& b) {
    return a.id == b.id && a.name == b.name && a.parent == b.parent && a.children == b.children &&
           a.local.matrix() == b.local.matrix() && a.surface == b.surface && a.width == b.width &&
           a.mesh.positions == b.mesh.positions && a.mesh.normals == b.mesh.normals &&
           a.mesh.triangles == b.mesh.triangles && a.symmetry_normal == b.symmetry_normal && a.origin == b.origin;
  }
};

/// The parts of a model and their hierarchy. A value type: copying it is how sessions undo.
class Scene {
 public:
  /// Adds a part placed at `world` (its frame in world coordinates) under `parent` (kNoPart for
  /// a root); the stored local transform keeps that world placement. Returns its new id.
  PartId add(Part part, const Eigen::Isometry3d& world, PartId parent = kNoPart);
  /// Removes a part; its children move to its parent, keeping their world placement.
  void remove(PartId id);
  bool contains(PartId id) const { return parts_.count(id) != 0; }
  /// Throws InvalidOperation for an unknown id.
  const Part& part(PartId id) const;
  Part& edit(PartId id);
  /// Ids in creation order.
  std::vector<PartId> ids() const;
  std::size_t size() const { return parts_.size(); }

  Eigen::Isometry3d world_transform(PartId id) const;
  /// Moves a part (and with it its children) so that its frame is `world`.
  void set_world_transform(PartId id, const Eigen::Isometry3d& world);
  /// Attaches `child` under `parent` (kNoPart: make it a root), keeping its world placement.
  /// Throws InvalidOperation when that would make a cycle.
  void reparent(PartId child, PartId parent);
  /// The part's mesh in world coordinates.
  Mesh world_mesh(PartId id) const;
  /// The part's surface in world coordinates (seed §4.2: moved, not refitted).
  VariationalImplicit world_surface(PartId id) const;
  /// A part and all its descendants, parents before children.
  std::vector<PartId> subtree(PartId id) const;

  friend bool operator==(const Scene&, const Scene&) = default;

 private:
  std::map<PartId, Part> parts_;
  PartId next_id_ = 1;
};

/// Adds an inflated blob as a root part whose frame sits at the blob's centre of mass (the
/// rotation pivot of seed §4.1), axes aligned with the world. Its symmetry plane is the plane it
/// was drawn on (normal toward the eye of `view`).
PartId add_blob(Scene& scene, Blob blob, const View& view, std::string name);

/// Volume centroid of a closed mesh (the vertex mean for a mesh without volume).
Eigen::Vector3d centre_of_mass(const Mesh& mesh);

}  // namespace inkshape::core
