#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core {

/// The world width the canvas spans at the drawing plane (docs/coordinates.md, seed §4.3: the
/// initially visible world is about 6 units wide).
inline constexpr double kCanvasWorldWidth = 6.0;

/// An orthographic view of the world: the eye looks along -forward() at the plane through the
/// origin. `rotation` maps world to view coordinates (rows: right, up, toward the eye); the
/// identity is the sketching view, looking down -z at the canvas.
struct View {
  Canvas canvas;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();

  double pixels_per_unit() const { return canvas.width / kCanvasWorldWidth; }
  Eigen::Vector3d right() const { return rotation.row(0).transpose(); }
  Eigen::Vector3d up() const { return rotation.row(1).transpose(); }
  /// Unit vector from the scene toward the eye.
  Eigen::Vector3d toward_eye() const { return rotation.row(2).transpose(); }

  /// A canvas point (pixels, y down) on the plane through the origin normal to the view (seed §4.3.1).
  Eigen::Vector3d canvas_to_world(double x_px, double y_px, double depth = 0.0) const {
    const double s = 1.0 / pixels_per_unit();
    const Eigen::Vector3d v((x_px - canvas.width / 2.0) * s, (canvas.height / 2.0 - y_px) * s, depth);
    return rotation.transpose() * v;
  }
  /// The canvas pixel a world point projects to, and its depth toward the eye.
  Eigen::Vector3d world_to_canvas(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d v = rotation * p;
    return {v.x() * pixels_per_unit() + canvas.width / 2.0, canvas.height / 2.0 - v.y() * pixels_per_unit(), v.z()};
  }
  /// A canvas displacement (pixels) as a world displacement in the view plane.
  Eigen::Vector3d canvas_delta_to_world(double dx_px, double dy_px) const {
    return rotation.transpose() * Eigen::Vector3d(dx_px, -dy_px, 0.0) / pixels_per_unit();
  }
  friend bool operator==(const View&, const View&) = default;
};

}  // namespace inkshape::core
