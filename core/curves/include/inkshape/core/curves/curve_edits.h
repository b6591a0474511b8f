#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/sketch/camera.h"

namespace inkshape::core {

/// Moves points `first` to `last` (inclusive) of a curve along the sight lines of `previous`, the
/// view it was drawn in, so that `current` sees point `anchor` at canvas point `to`; the others of
/// the range move as far along their own sight lines (seed §5.1.2, "select and move individual
/// points or segments of the curve along the epipolar lines"; the whole range is "translate a
/// stroke along the epipolar lines"). `previous` still sees the curve as drawn. Throws InvalidInput
/// for a range or anchor outside the curve, or views too alike.
std::vector<Eigen::Vector3d> move_along_sight_lines(const std::vector<Eigen::Vector3d>& curve, const Camera& previous,
                                                    const Camera& current, std::size_t first, std::size_t last,
                                                    std::size_t anchor, const Eigen::Vector2d& to);

/// The seed's shear (§5.1.2): interior point C is dragged along its sight line of `previous` until
/// `current` sees it at `to`; the end points A and B stay, and every point between moves along its
/// own sight line to the plane through A, B and the moved C. Throws InvalidInput for an end point,
/// a point outside the curve, A, B and C in one line, or a sight line that runs along the plane.
std::vector<Eigen::Vector3d> shear_curve(const std::vector<Eigen::Vector3d>& curve, const Camera& previous,
                                         const Camera& current, std::size_t index, const Eigen::Vector2d& to);

}  // namespace inkshape::core
