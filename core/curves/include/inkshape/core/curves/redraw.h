#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/curves/epipolar_lines.h"
#include "inkshape/core/curves/redraw_alignment.h"
#include "inkshape/core/curves/sight_line_depths.h"
#include "inkshape/core/sketch/camera.h"

namespace inkshape::core {

/// How a redrawn stroke is matched to the curve's epipolar lines.
enum class RedrawMatching {
  /// seed §5.1.2: stroke segment by segment, the first epipolar line it crosses from the one after
  /// the last match on; a segment that crosses none is skipped.
  seed,
  /// Ours: every crossing of every epipolar line with the stroke is a candidate, and the matched
  /// candidates must advance along the stroke as the curve's points advance along the curve. A
  /// dynamic program picks the most points so matched, then the most even spacing along the
  /// stroke; the stroke may be drawn in either direction. It keeps the seed's Figure 5.7 spiral,
  /// whose lines each cross the stroke several times, from matching points to the wrong turn.
  monotone,
};

struct RedrawOptions {
  RedrawMatching matching = RedrawMatching::monotone;
  double stroke_spacing_px = 1.0;  // seed matching: the stroke is resampled this fine first
  int window = 64;                 // monotone: a match may follow one this many points back at most
  RedrawAlignmentOptions alignment;  // monotone: the stroke's direction, size and place (docs/curves.md §3b)
  SightLineDepthOptions depths;      // monotone: the depths fitted to the matches (§3c)
};

/// A redrawn curve.
struct RedrawnCurve {
  std::vector<Eigen::Vector3d> points;
  std::vector<bool> matched;  // the stroke crossed the point's epipolar line
  std::size_t matched_count = 0;
  bool reversed = false;  // monotone: the stroke was drawn from the curve's end to its start
  double scale = 1;       // ... and at 1 / scale of the size its lines say
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();  // ... and this far off them (canvas px)
};

/// Redraws a 3D curve from a second view (seed §5.1.2 steps 3-4): the stroke drawn in `current`
/// (canvas px) is matched to the epipolar lines of `previous`, the view the curve was last drawn
/// in, and each matched point moves along its sight line to where `current` sees the match, so
/// that `previous` still sees the curve as it was drawn. A point the stroke does not match moves
/// along its sight line as its matched neighbours do (by index; the ends as the nearest match),
/// where the seed leaves it in place, so the curve stays smooth and still keeps its projection.
/// Throws InvalidInput for a stroke of fewer than two points, one that matches no point, or views
/// too alike to give epipolar lines.
RedrawnCurve redraw_curve(const std::vector<Eigen::Vector3d>& curve, const Camera& previous, const Camera& current,
                          const std::vector<Eigen::Vector2d>& stroke, const RedrawOptions& options = {});

}  // namespace inkshape::core
