#pragma once

#include <Eigen/Core>

#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

enum class Projection { orthographic, perspective };

/// A line in space: origin + t * direction.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

/// A sketching camera (seed §5.1.2 step 1): a view's orientation and canvas with its projection.
/// Both projections agree on the plane through the origin facing the eye: a canvas point there is
/// the same world point (View::canvas_to_world), so a stroke drawn in a view lies on that plane
/// whatever the projection. A perspective eye sits `eye_distance` world units from the origin.
struct Camera {
  View view;
  Projection projection = Projection::orthographic;
  double eye_distance = 20.0;  // world units (perspective); the canvas spans 6 at the origin

  /// The eye point of a perspective camera.
  Eigen::Vector3d eye() const { return view.toward_eye() * eye_distance; }
  /// The canvas pixel (x, y, y down) a world point projects to, and its depth toward the eye (view
  /// z). Throws InvalidInput for a point at or behind a perspective eye.
  Eigen::Vector3d project(const Eigen::Vector3d& p) const;
  /// The world point under canvas point `px` on the plane through the origin facing the eye.
  Eigen::Vector3d on_view_plane(const Eigen::Vector2d& px) const { return view.canvas_to_world(px.x(), px.y()); }
  /// The ray of points that project to canvas point `px`, from the eye (perspective) or from the
  /// view plane (orthographic), directed into the scene (unit).
  Ray ray(const Eigen::Vector2d& px) const;
  /// The ray from the eye through world point `p` that the camera sees as one point, as a line
  /// through p (origin p): toward the eye, unit (seed §5.1.1's ray from the optical centre).
  Ray sight_line(const Eigen::Vector3d& p) const;
  friend bool operator==(const Camera&, const Camera&) = default;
};

}  // namespace inkshape::core
