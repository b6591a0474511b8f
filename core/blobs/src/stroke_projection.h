#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/geometry/contour_generator.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core::detail {

/// A canvas stroke placed in 3D between two silhouettes (seed §4.3.3 and §4.3.4).
struct ProjectedStroke {
  Eigen::Vector3d start, end;  // S and E: the nearest silhouette points to the ends
  Eigen::Vector3d start_normal, end_normal;
  std::vector<Eigen::Vector3d> points;   // resampled stroke on the plane through S and E
  std::vector<Eigen::Vector3d> normals;  // in-plane normals of the curve (sign not chosen)
};

/// The point of a silhouette nearest (in canvas pixels) to a canvas point, and its distance.
/// Throws InvalidOperation for an empty silhouette.
std::pair<const SilhouettePoint*, double> nearest_in_image(const std::vector<SilhouettePoint>& silhouette,
                                                           const View& view, const Eigen::Vector2d& q);

/// Snaps the stroke's first point to the nearest (in canvas pixels) point of `start_silhouette`
/// and its last to `end_silhouette`, and projects the stroke along the view onto the plane
/// through S and E parallel to their mean normal (the view plane through S and E when that plane
/// would contain the view direction). Throws InvalidOperation when an end is more than `snap_px`
/// from its silhouette, or a silhouette is empty.
ProjectedStroke project_between_silhouettes(const Stroke& stroke, const View& view,
                                            const std::vector<SilhouettePoint>& start_silhouette,
                                            const std::vector<SilhouettePoint>& end_silhouette, double snap_px,
                                            double resample_px);

}  // namespace inkshape::core::detail
