#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/curves/epipolar_lines.h"

namespace inkshape::core {

struct RedrawAlignmentOptions {
  double decisive_px = 8;       // ends this much closer across the lines decide the direction
  double max_scale_error = 0.15;  // a redraw is taken as up to this much too large or small
  double max_shift_px = 24;     // ... and as far off
  double regularization = 1e-3;  // pulls the fit to no change where the lines cannot tell
};

/// How a redraw stroke is laid over a curve's epipolar lines (docs/curves.md §3b).
struct RedrawAlignment {
  bool reversed = false;  // the stroke runs from the curve's last point to its first
  double scale = 1;       // the stroke as drawn is 1 / scale of the size its lines say
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> stroke;  // the stroke corrected, in the curve's direction
};

/// The direction, size and place of a redraw (docs/curves.md §3b, seed §5.2's both drawings as
/// evidence). The direction: the one whose ends lie nearer the lines of the curve's ends, across
/// them (no change of depth moves an end across its line); when that does not decide, nearer the
/// curve's ends as the view sees them now; when neither does, the way the curve was drawn. The
/// size and place: the scale about the stroke's middle
/// and the shift that put its ends, and its extremes across the lines, on the curve's, in least
/// squares; nothing where the lines cannot tell.
RedrawAlignment align_redraw(const std::vector<EpipolarLine>& lines, const std::vector<Eigen::Vector2d>& stroke,
                             const RedrawAlignmentOptions& options = {});

}  // namespace inkshape::core
