#pragma once

#include <Eigen/Core>

#include "inkshape/core/scene/scene.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// Moves a part and its children by a world displacement (seed §4.1: translate in the view plane
/// or along the ground; children follow because their transforms are relative). Throws
/// InvalidOperation for an unknown part or a displacement that is not finite.
void translate_part(Scene& scene, PartId id, const Eigen::Vector3d& world_delta);

/// The world displacement of a drag in the view plane by (dx, dy) canvas pixels.
Eigen::Vector3d view_plane_drag(const View& view, double dx_px, double dy_px);

/// The world displacement in the ground (xz) plane of dragging a part's shadow from canvas point
/// `from` to `to` (seed §4.1 after Herndon et al.): the rays through both points meet the ground
/// plane at height `ground_y`. When the view sees the ground edge-on (the sketching view), the
/// horizontal drag moves along the view's right and the vertical drag away from the eye.
Eigen::Vector3d ground_drag(const View& view, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double ground_y);

enum class Pivot {
  centre_of_mass,       // of the part's mesh
  parent_intersection,  // centre of the part of the blob inside its parent (seed §4.1)
};

/// Rotates a part (and its children) by `angle` radians about a world axis through the pivot.
/// Throws InvalidOperation for an unknown part, a zero axis or an angle that is not finite.
void rotate_part(Scene& scene, PartId id, const Eigen::Vector3d& world_axis, double angle, Pivot pivot);

/// The pivot point in world coordinates. For parent_intersection: the mean of the part's mesh
/// vertices inside its parent's surface, which generalizes the seed's ellipsoid-only version;
/// the centre of mass when the part has no parent or does not enter it.
Eigen::Vector3d pivot_point(const Scene& scene, PartId id, Pivot pivot);

}  // namespace inkshape::core
