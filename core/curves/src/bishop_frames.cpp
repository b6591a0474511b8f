#include "inkshape/core/curves/bishop_frames.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

/// The unit directions of the edges; throws for a zero-length one.
std::vector<Eigen::Vector3d> edge_directions(const std::vector<Eigen::Vector3d>& p) {
  if (p.size() < 2) throw InvalidInput("a curve needs at least two points for its frames");
  std::vector<Eigen::Vector3d> e;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Eigen::Vector3d d = p[i + 1] - p[i];
    if (d.norm() == 0)
      throw InvalidInput("points " + std::to_string(i + 1) + " and " + std::to_string(i + 2) +
                         " of the curve coincide: its edge has no direction");
    e.push_back(d.normalized());
  }
  return e;
}

/// The rotation about a x b taking unit a to unit b, by `fraction` of the angle between them.
Eigen::Matrix3d turn(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double fraction) {
  const Eigen::Vector3d axis = a.cross(b);
  const double angle = std::atan2(axis.norm(), a.dot(b));
  if (axis.norm() < 1e-15) return Eigen::Matrix3d::Identity();  // collinear: no turn
  return Eigen::AngleAxisd(fraction * angle, axis.normalized()).toRotationMatrix();
}

Eigen::Vector3d first_b1(const Eigen::Vector3d& t, const std::optional<Eigen::Vector3d>& wanted) {
  Eigen::Vector3d seed = Eigen::Vector3d::Zero();
  if (wanted) seed = *wanted - wanted->dot(t) * t;
  if (seed.norm() < 1e-9) {
    Eigen::Index axis = 0;
    t.cwiseAbs().minCoeff(&axis);
    seed = Eigen::Vector3d::Unit(axis) - t[axis] * t;
  }
  return seed.normalized();
}

}  // namespace

// seed §5.1.3.
std::vector<BishopFrame> bishop_frames(const std::vector<Eigen::Vector3d>& polyline,
                                       const std::optional<Eigen::Vector3d>& b1_start) {
  const std::vector<Eigen::Vector3d> e = edge_directions(polyline);
  std::vector<Eigen::Vector3d> edge_b1{first_b1(e[0], b1_start)};  // b1 along each edge
  for (std::size_t i = 1; i < e.size(); ++i) {
    if (e[i - 1].dot(e[i]) < -1 + 1e-12)
      throw InvalidInput("the curve turns back on itself at point " + std::to_string(i + 1) +
                         ": its edges there point in opposite directions, so no frame can follow it");
    const Eigen::Vector3d b = turn(e[i - 1], e[i], 1.0) * edge_b1.back();
    edge_b1.push_back((b - b.dot(e[i]) * e[i]).normalized());  // keep it orthonormal over long curves
  }
  std::vector<BishopFrame> frames(polyline.size());
  auto frame = [](const Eigen::Vector3d& t, const Eigen::Vector3d& b1) { return BishopFrame{t, b1, t.cross(b1)}; };
  frames.front() = frame(e.front(), edge_b1.front());
  frames.back() = frame(e.back(), edge_b1.back());
  for (std::size_t i = 1; i + 1 < polyline.size(); ++i) {
    const Eigen::Matrix3d half = turn(e[i - 1], e[i], 0.5);
    const Eigen::Vector3d t = (half * e[i - 1]).normalized();
    const Eigen::Vector3d b1 = half * edge_b1[i - 1];
    frames[i] = frame(t, (b1 - b1.dot(t) * t).normalized());
  }
  return frames;
}

}  // namespace inkshape::core
