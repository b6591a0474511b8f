#pragma once

#include <Eigen/Core>

namespace inkshape::viewer {

/// The orbit camera. The default is the sketching view: orthographic, looking down -z at the
/// canvas, whose width spans 6 world units (docs/protocol.md), so a part lies over its drawing.
struct Camera {
  double yaw = 0, pitch = 0;  // degrees; world-to-view = Rx(pitch) Ry(yaw)
  double zoom = 1;            // > 1 magnifies
  Eigen::Vector2d pan{0, 0};  // world units in the view plane
  /// World to view, the orbit alone (what the daemon's view is, protocol camera frame).
  Eigen::Matrix3d rotation() const;
  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(int width, int height) const;

  /// The canvas point (px) under a window point (px, y down) of a window of `window_size`, on the plane
  /// through the origin that faces the eye, where the live ink and the overlay are drawn: how a
  /// mouse press reaches the drawing (a handle's drag, seed §3.8), in any orbit.
  /// The canvas is `canvas` (width, height) px.
  Eigen::Vector2d canvas_point(const Eigen::Vector2d& window, const Eigen::Vector2i& window_size,
                               const Eigen::Vector2i& canvas) const;
  /// Window px per canvas px at this zoom (the same along both axes).
  double window_px_per_canvas_px(const Eigen::Vector2i& window_size, const Eigen::Vector2i& canvas) const;
};

}  // namespace inkshape::viewer
