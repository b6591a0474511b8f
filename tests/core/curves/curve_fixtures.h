#pragma once

// Cameras and known 3D curves for the multi-view curve tests (seed chapter 5).
#include <algorithm>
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

/// A bump whose two halves look alike along horizontal epipolar lines: symmetric in x, out of the
/// plane in z (the cord's halves do not; this one's do).
inline Eigen::Vector3d bump(double u) {
  const double x = -2 + 4 * u;
  return {x, 0.9 * std::exp(-1.5 * x * x), 0.9 * std::exp(-2 * x * x)};
}

/// A wave, two periods across, its ends at one height, swinging out of the plane and back.
inline Eigen::Vector3d wave(double u) {
  const double x = -2 + 4 * u;
  return {x, 0.45 * std::cos(M_PI * x), 0.6 * std::sin(M_PI * x / 2)};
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

/// Mean distance from each point of `a` to the polyline `truth` (for curves sampled differently).
inline double mean_distance_to(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& truth) {
  double sum = 0;
  for (const auto& p : a) {
    double best = 1e300;
    for (std::size_t i = 1; i < truth.size(); ++i) {
      const Eigen::Vector3d u = truth[i - 1], v = truth[i];
      const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (u + t * (v - u) - p).norm());
    }
    sum += best;
  }
  return sum / static_cast<double>(a.size());
}

/// Mean distance between corresponding points.
inline double mean_distance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).norm();
  return sum / static_cast<double>(a.size());
}

}  // namespace inkshape::core::test_fixtures
