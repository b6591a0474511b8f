#pragma once

#include <optional>

#include <Eigen/Core>

#include "inkshape/protocol/protocol.h"

namespace inkshape::viewer {

/// The centre (canvas px) of the overlay's handle (label 4, a closed square around a movable
/// control point, seed §3.8) nearest `at`, if one lies within `radius` canvas px: what a press
/// there starts to drag.
std::optional<Eigen::Vector2d> handle_at(const protocol::Overlay& overlay, const Eigen::Vector2d& at, double radius);

}  // namespace inkshape::viewer
