#pragma once

// Cameras and known 3D curves for the multi-view curve tests (seed chapter 5).
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "inkshape/core/sketch/camera.h"

namespace inkshape::core::test_fixtures {

/// A camera turned by yaw about y, then pitch about x (world-to-view = Rx(pitch) Ry(yaw), as the
/// viewer orbits), on the 1024 x 768 canvas.
inline Camera camera(double yaw_deg, double pitch_deg = 0, Projection p = Projection::orthographic) {
  Camera c;
  c.view.canvas = {1024, 768};
  c.projection = p;
  c.view.rotation = (Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitX()) *
                     Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
  return c;
}

inline std::vector<Eigen::Vector3d> sampled(const std::function<Eigen::Vector3d(double)>& f, int n) {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= n; ++i) p.push_back(f(static_cast<double>(i) / n));
  return p;
}

/// A helix segment, axis along y, one and a half turns.
inline Eigen::Vector3d helix(double u) {
  const double t = 3 * M_PI * u;
  return {std::cos(t), -1.2 + 2.4 * u, std::sin(t)};
}

/// A cord in the xy-plane with a bump out of it in z (Figure 5.5).
inline Eigen::Vector3d cord(double u) {
  const double x = -2 + 4 * u;
  return {x, 0.4 * std::sin(2.5 * x), 1.1 * std::exp(-x * x * 2)};
}

/// The projection of a curve into a camera, as the stroke a user draws there.
inline std::vector<Eigen::Vector2d> drawn(const std::vector<Eigen::Vector3d>& curve, const Camera& c) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : curve) out.push_back(c.project(p).head<2>());
  return out;
}

/// ... and that stroke lifted onto the camera's view plane: the curve as first drawn.
inline std::vector<Eigen::Vector3d> on_view_plane(const std::vector<Eigen::Vector2d>& stroke, const Camera& c) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& q : stroke) out.push_back(c.on_view_plane(q));
  return out;
}

inline double length(const std::vector<Eigen::Vector3d>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

/// Mean distance between corresponding points.
inline double mean_distance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).norm();
  return sum / static_cast<double>(a.size());
}

}  // namespace inkshape::core::test_fixtures
