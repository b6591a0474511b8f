#pragma once

#include <vector>

#include "inkshape/core/completion/clean_stroke.h"

namespace inkshape::core {

struct TeeSnapOptions {
  // An end that crossed a contour within this much arc of it is cut back there; an end this far
  // short of a contour, straight on, is extended onto it. A hand misses by 4 px along the stem, and
  // its 2 px wobble across the contour moves the meeting point by 2 / sin(angle) along a slanting stem.
  double overshoot_px = 12.0;
  double undershoot_px = 12.0;
  double own_arc_px = 36.0;     // a stroke's own contour counts this far along it from the end (3 tee_px)
  double chord_px = 10.0;       // the direction of an end is the chord this long
};

/// One open end the snapping moved.
struct TeeSnap {
  std::vector<int> stroke;  // the input strokes of the stroke it is an end of
  bool at_start = false;
  double trimmed_px = 0;    // cut back to the contour it ran past
  double extended_px = 0;   // extended to the contour it stopped short of
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

/// Snaps open ends onto the contours they meet (docs/contour_labels.md §3.3, seed §3.4.2): an end
/// that crossed another contour (or its own, `own_arc_px` away) in its last `overshoot_px` is cut
/// at the crossing; an end whose straight continuation meets a contour within `undershoot_px` is
/// extended to it. Either way the end then lies on that contour, a T-junction. Returns the moves.
std::vector<TeeSnap> snap_tee_ends(std::vector<CleanStroke>& strokes, const TeeSnapOptions& options = {});

}  // namespace inkshape::core
