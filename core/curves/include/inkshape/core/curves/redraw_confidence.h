#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/sketch/camera.h"

namespace inkshape::core {

struct RedrawConfidenceOptions {
  double hand_px = 2.0;       // how far a hand's redraw strays from where it means (its wobble)
  double min_sine = 0.1;      // a line crossing the stroke more glancingly counts as this (the fit bridges it)
};

/// The mean depth error to expect of a redraw of `curve` from `current` (docs/curves.md §3d), as a
/// fraction of the curve's length: at each point, a hand's stray across the stroke divided by how
/// far the view sees the point move per unit of depth along its sight line, and by the sine of the
/// angle at which its epipolar line crosses the curve as the view sees it now. Infinite when the
/// view looks along a sight line. Views whose figure is over a threshold are too close to redraw
/// from: the status line says to turn further (measured in docs/curves.md §3d).
double expected_redraw_error(const std::vector<Eigen::Vector3d>& curve, const Camera& previous, const Camera& current,
                             const RedrawConfidenceOptions& options = {});

}  // namespace inkshape::core
