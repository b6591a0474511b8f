#pragma once

// Hand-drawn variants of exact drawings: what a person's pen makes of a stroke. The oracle for the
// contour cleanup (docs/contour_labels.md §3) and the multi-view redraw (docs/curves.md §3): each
// variant, whatever its seed, must give what the exact drawing gives.
//
// The model, per stroke (issue figures):
// - a slow wobble across the stroke, at most `wobble_px`, from three sines of long wavelength;
// - pen jitter, Gaussian with sigma `jitter_px`, on every sample;
// - uneven spacing between samples, `spacing_min_px` to `spacing_max_px`, as the pen's speed varies
//   smoothly along the stroke;
// - an end that meets another contour (a tee) stops up to `end_miss_px` short of it or runs up to
//   that far past it;
// - a closed loop ends up to `loop_gap_px` short of its start (the distance between the ends, wobble
//   included) or runs on past its start by up to `loop_overlap_px`;
// - with probability `piece_probability`, the stroke is drawn in 2 or 3 pieces, each new piece put
//   down within `piece_gap_px` of where the last one lifted (before it, after it or beside it).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core::test_hand {

struct HandOptions {
  double wobble_px = 2.0;
  double wobble_wavelength_min_px = 70, wobble_wavelength_max_px = 220;
  double jitter_px = 0.35;
  double spacing_min_px = 1.5, spacing_max_px = 7.0;
  double end_miss_px = 4.0;
  double loop_gap_px = 6.0;
  double loop_overlap_px = 8.0;
  double piece_gap_px = 6.0;
  double piece_probability = 0.5;
  int max_pieces = 3;
  double tee_px = 3.0;  // an exact stroke's end this close to another contour is a tee (as the oracle)
};

/// The stroke's points as positions.
std::vector<Eigen::Vector2d> positions(const Stroke& s);

/// The distance from x to the polyline p, leaving out its segments skip_lo + 1 ... skip_hi.
double distance_to_polyline(const Eigen::Vector2d& x, const std::vector<Eigen::Vector2d>& p, std::size_t skip_lo,
                            std::size_t skip_hi);

/// A hand-drawn variant of an exact drawing (see the file's comment), the same for the same seed.
Sketch hand_drawn(const Sketch& exact, std::uint32_t seed, const HandOptions& o = {});

/// A hand's version of one open line as drawn (its ends where they are): wobble, jitter, uneven
/// spacing.
std::vector<Eigen::Vector2d> hand_drawn_line(const std::vector<Eigen::Vector2d>& exact, std::uint32_t seed,
                                             const HandOptions& o = {});

/// How a person draws a curve again from another view: a few percent larger or smaller (about a
/// point near its middle) and a few pixels off (its ends off the lines they should be on), by hand.
struct RedrawHand {
  double scale_min = 0.03, scale_max = 0.05;  // |scale - 1|, either sign
  double shift_px = 4;                        // at most, in any direction
  HandOptions hand;
};

/// A curve drawn again by hand from another view (RedrawHand), the same for the same seed.
std::vector<Eigen::Vector2d> hand_redrawn(const std::vector<Eigen::Vector2d>& exact, std::uint32_t seed,
                                          const RedrawHand& o = {});

}  // namespace inkshape::core::test_hand
