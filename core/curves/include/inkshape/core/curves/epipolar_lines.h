#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/sketch/camera.h"

namespace inkshape::core {

/// An epipolar line in a view's canvas (px): through `point`, the curve point's projection, along
/// the unit `direction`.
struct EpipolarLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

/// For each point of a 3D curve, its epipolar line in `current` (seed §5.1.1): the projection of
/// `previous`'s sight line through the point (the ray from its eye), along which the point can move
/// without moving in `previous`. Throws InvalidInput when `current` looks along a sight line, so
/// that the line is seen as a point (the two views are too alike: turn further).
std::vector<EpipolarLine> epipolar_lines(const std::vector<Eigen::Vector3d>& curve, const Camera& previous,
                                         const Camera& current);

/// The distance along `previous`'s sight line through `p` (world units, toward its eye) at which
/// `current` sees canvas point `q` (least squares when q is off the line): the point p + t * (the
/// sight line's direction) keeps p's place in `previous` and goes to q in `current`.
double sight_line_parameter(const Eigen::Vector3d& p, const Camera& previous, const Camera& current,
                            const Eigen::Vector2d& q);

}  // namespace inkshape::core
