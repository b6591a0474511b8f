#pragma once

#include <string>
#include <vector>

#include "inkshape/core/completion/stroke_joins.h"
#include "inkshape/core/completion/stroke_smoothing.h"
#include "inkshape/core/completion/tee_snapping.h"
#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core {

struct StrokeCleanupOptions {
  bool enabled = true;  // false: the strokes go to completion as drawn
  StrokeSmoothingOptions smoothing;
  StrokeJoinOptions joins;
  TeeSnapOptions snapping;
  double closed_px = 1.0;          // a stroke whose ends are this close is a loop as given
  double max_length_px = 200000;   // a drawing longer than this (all strokes) is refused
};

/// A contour drawing as completion reads it, and what the cleanup did to it.
struct StrokeCleanup {
  Sketch sketch;                          // the cleaned strokes; a closed one repeats its first point last
  std::vector<std::vector<int>> sources;  // per cleaned stroke, the input strokes it was made from
  std::vector<StrokeJoin> joins;          // loops closed and pieces joined, in order
  std::vector<TeeSnap> snaps;             // ends snapped onto the contours they meet
  /// Whether the cleanup changed the drawing (closed, joined, or an end moved by a pixel or more),
  /// beyond smoothing.
  bool changed() const;
};

/// One line for a status bar: "closed stroke 2; stroke 4 continues stroke 3; 2 ends snapped onto
/// the contour met", or empty when nothing was closed, joined or snapped by a pixel or more. Strokes
/// are numbered as in the input, from 0. With `stroke`, only what involves that input stroke.
std::string describe(const StrokeCleanup& cleanup, int stroke = -1);

/// The cleanup of hand-drawn contour strokes before figural completion (docs/contour_labels.md §3,
/// seed §3.4.1-3.4.2): the pen's jitter smoothed out without rounding drawn corners, loops whose
/// ends nearly meet closed and pieces drawn end to start joined (overlaps trimmed), open ends
/// snapped onto the contours they meet (overshoots trimmed, short ends extended), every stroke
/// evenly resampled. Throws InvalidInput for a point that is not a finite number, a stroke with
/// fewer than 2 distinct points, or a drawing longer than max_length_px.
StrokeCleanup clean_contour_strokes(const Sketch& sketch, const StrokeCleanupOptions& options = {});

}  // namespace inkshape::core
