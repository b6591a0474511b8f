#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/scene/scene.h"
#include "inkshape/core/sketch/camera.h"

namespace inkshape::core {

/// A curve part's payload. Throws InvalidOperation for an unknown part or one that is not a curve.
const CurvePayload& curve_payload(const Scene& scene, PartId id);

/// A curve part's points in world coordinates (seed ch. 5 works in the world). Throws
/// InvalidOperation for an unknown part or one that is not a curve.
std::vector<Eigen::Vector3d> world_curve(const Scene& scene, PartId id);

/// The thin tube a curve part shows as (and is picked by) until it becomes a cylinder.
Mesh curve_display_mesh(const std::vector<Eigen::Vector3d>& world_points, double radius = 0.025);

/// Adds a curve (world points, drawn in `drawn_in`) as a root part whose frame sits at the points'
/// centroid. Throws InvalidInput for fewer than two distinct points.
PartId add_curve(Scene& scene, const std::vector<Eigen::Vector3d>& world_points, std::vector<double> pressure,
                 const Camera& drawn_in, std::string name);

/// Gives curve part `id` new world points, last drawn in `drawn_in` (a redraw, seed §5.1.2), in
/// place: same id, frame and hierarchy; its sections stay.
void set_curve(Scene& scene, PartId id, const std::vector<Eigen::Vector3d>& world_points, const Camera& drawn_in);

}  // namespace inkshape::core
