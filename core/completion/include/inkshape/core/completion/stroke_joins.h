#pragma once

#include <vector>

#include "inkshape/core/completion/clean_stroke.h"

namespace inkshape::core {

struct StrokeJoinOptions {
  double loop_gap_px = 10.0;   // a stroke whose ends are this close closes (a hand misses by up to 6 px)
  double piece_gap_px = 9.0;   // an end this close to another stroke's start continues into it
  double overlap_px = 14.0;    // an end may run on past the start it meets by this much arc (a hand: 8 px)
  double beside_px = 6.0;      // ... beside it, within this and the gap
  double max_turn = 1.05;      // the two ends' directions of travel differ by less (radians)
  double chord_px = 10.0;      // the direction of travel at an end is the chord this long
  double min_loop_px = 40.0;   // a loop is at least this long, and 6 times its gap
};

/// One join the cleanup made.
struct StrokeJoin {
  bool closed = false;       // a loop closed; otherwise `from` continued into `to`
  std::vector<int> from, to;  // the input strokes of the two joined (the same for a loop)
  double gap_px = 0;         // how far apart the ends were (0 where they crossed or overlapped)
  double trimmed_px = 0;     // how much overlap was cut away
};

/// Closes loops whose ends nearly meet and joins pieces drawn end to start (docs/contour_labels.md
/// §3.1, seed §3.4.2's snapping): an end that stops short of the start it meets is joined across
/// the gap, one that runs on past it is cut back where the two cross, or where one end lies beside
/// the other stroke. Ends join only when they travel the same way. The closest pair is joined
/// first, then the next, until none is left. Returns what was joined, in order.
std::vector<StrokeJoin> join_strokes(std::vector<CleanStroke>& strokes, const StrokeJoinOptions& options = {});

}  // namespace inkshape::core
