#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/scene/part.h"

namespace inkshape::core {

/// The parts of a model and their hierarchy. A value type: copying it is how sessions undo, and
/// it is cheap, since parts share their shapes (part.h).
class Scene {
 public:
  /// Adds a part placed at `world` (its frame in world coordinates) under `parent` (kNoPart for
  /// a root); the stored local transform keeps that world placement. Returns its new id. Throws
  /// InvalidOperation for a part without a shape or an unknown parent.
  PartId add(Part part, const Eigen::Isometry3d& world, PartId parent = kNoPart);
  /// Removes a part; its children move to its parent, keeping their world placement. Throws
  /// InvalidOperation for an unknown id (as every accessor below that takes an id).
  void remove(PartId id);
  bool contains(PartId id) const { return parts_.count(id) != 0; }
  /// Throws InvalidOperation for an unknown id.
  const Part& part(PartId id) const;
  /// The part to change in place (its header; a new shape replaces the shared one). Throws
  /// InvalidOperation for an unknown id.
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
  /// A part and all its descendants, parents before children.
  std::vector<PartId> subtree(PartId id) const;

  friend bool operator==(const Scene&, const Scene&) = default;

 private:
  std::map<PartId, Part> parts_;
  PartId next_id_ = 1;
};

/// Volume centroid of a closed mesh (the vertex mean for a mesh without volume).
Eigen::Vector3d centre_of_mass(const Mesh& mesh);

}  // namespace inkshape::core
