#include "inkshape/core/sketch/camera.h"

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

// A perspective camera scales view coordinates by d / (d - z): 1 on the plane through the origin,
// so both projections map that plane to the canvas as View does.
Eigen::Vector3d Camera::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d v = view.rotation * p;
  double scale = 1.0;
  if (projection == Projection::perspective) {
    if (v.z() >= eye_distance) throw InvalidInput("a point at or behind the eye cannot be projected");
    scale = eye_distance / (eye_distance - v.z());
  }
  const double ppu = view.pixels_per_unit();
  return {v.x() * scale * ppu + view.canvas.width / 2.0, view.canvas.height / 2.0 - v.y() * scale * ppu, v.z()};
}

Ray Camera::ray(const Eigen::Vector2d& px) const {
  const Eigen::Vector3d on_plane = on_view_plane(px);
  if (projection == Projection::orthographic) return {on_plane, -view.toward_eye()};
  return {eye(), (on_plane - eye()).normalized()};
}

Ray Camera::sight_line(const Eigen::Vector3d& p) const {
  if (projection == Projection::orthographic) return {p, view.toward_eye()};
  const Eigen::Vector3d to_eye = eye() - p;
  if (to_eye.norm() == 0) throw InvalidInput("a point at the eye has no sight line");
  return {p, to_eye.normalized()};
}

}  // namespace inkshape::core
