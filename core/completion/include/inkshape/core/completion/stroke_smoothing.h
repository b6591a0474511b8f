#pragma once

#include <vector>

#include "inkshape/core/completion/clean_stroke.h"

namespace inkshape::core {

struct StrokeSmoothingOptions {
  double spacing_px = 2.0;       // the stroke is resampled this evenly before smoothing and after
  double sigma_px = 3.0;         // the Gaussian's width along the stroke: the pen's jitter, not its shape
  double corner_chord_px = 8.0;  // a turn is measured between chords this long ...
  double corner_angle = 1.0;     // ... and a drawn corner turns more than this (radians), at that scale
                                 // and at twice it (it persists; jitter does not)
};

/// The stroke resampled at even arc-length steps of about `spacing` px (its ends kept; a closed
/// stroke around its closing segment too), pressure and time interpolated.
std::vector<StrokePoint> resample_evenly(const std::vector<StrokePoint>& points, bool closed, double spacing);

/// The drawn corners of an evenly resampled stroke (docs/contour_labels.md §3.2): the points where
/// the chords of `corner_chord_px` before and after turn by more than `corner_angle`, and those of
/// twice that length by more than 0.7 of it, each the sharpest within a chord of it.
std::vector<std::size_t> drawn_corners(const std::vector<StrokePoint>& points, bool closed,
                                       const StrokeSmoothingOptions& options = {});

/// Smooths the pen's jitter out of a stroke without rounding its corners (docs/contour_labels.md
/// §3.2): resampled evenly, then a Gaussian along it, run by run between the pinned points (its
/// ends when open, its drawn corners), each run reflected through its pins so that they stay put
/// and the stroke keeps its direction into them. Returns the smoothed, evenly resampled stroke.
std::vector<StrokePoint> smooth_stroke(const std::vector<StrokePoint>& points, bool closed,
                                       const StrokeSmoothingOptions& options = {});

}  // namespace inkshape::core
