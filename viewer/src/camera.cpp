#include "inkshape/viewer/camera.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace inkshape::viewer {

Eigen::Matrix3d Camera::rotation() const {
  return (Eigen::AngleAxisd(pitch * M_PI / 180, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(yaw * M_PI / 180, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Matrix4d Camera::view() const {
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.topLeftCorner<3, 3>() = rotation();
  v(0, 3) = -pan.x();
  v(1, 3) = -pan.y();
  return v;
}

Eigen::Matrix4d Camera::projection(int width, int height) const {
  const double half_w = 3.0 / zoom, half_h = half_w * height / std::max(width, 1);
  const double near = -50, far = 50;
  Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
  p(0, 0) = 1 / half_w;
  p(1, 1) = 1 / half_h;
  p(2, 2) = -2 / (far - near);
  p(2, 3) = -(far + near) / (far - near);
  return p;
}

// The overlay is drawn at view-plane point (u, v) = ((x - W/2), (H/2 - y)) * 6/W of canvas point
// (x, y) (renderer.cpp); the view only pans it, and the orthographic projection scales it.
Eigen::Vector2d Camera::canvas_point(const Eigen::Vector2d& window, const Eigen::Vector2i& window_size,
                                     const Eigen::Vector2i& canvas) const {
  const double half_w = 3.0 / zoom, half_h = half_w * window_size.y() / std::max(window_size.x(), 1);
  const double ndc_x = 2 * window.x() / std::max(window_size.x(), 1) - 1;
  const double ndc_y = 1 - 2 * window.y() / std::max(window_size.y(), 1);
  const double u = ndc_x * half_w + pan.x(), v = ndc_y * half_h + pan.y();
  const double s = 6.0 / std::max(canvas.x(), 1);
  return {u / s + canvas.x() / 2.0, canvas.y() / 2.0 - v / s};
}

double Camera::window_px_per_canvas_px(const Eigen::Vector2i& window_size, const Eigen::Vector2i& canvas) const {
  return zoom * std::max(window_size.x(), 1) / std::max(canvas.x(), 1);
}

}  // namespace inkshape::viewer
