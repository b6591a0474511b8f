#pragma once

#include "inkshape/core/hidden_cusp_table.h"
#include "inkshape/cusp_table/walk_field.h"

namespace inkshape::cusp_table {

/// Where the search looks for the hidden cusp, in the normalized frame (tee at the origin, cusp on
/// the unit circle), and how finely.
struct MeetingSearchOptions {
  double x_min = -2.5, x_max = 3.5, y_max = 3.0;
  double coarse_step = 0.125;  // normalized units
  int coarse_theta = 24;
  double finest_step = 0.002;
  /// Ours: the hidden cusp keeps this far (normalized) from the tee and the cusp. Every walk passes
  /// through the first steps after its start, so the product of densities can peak right at one
  /// endpoint, which would make one hidden piece vanish (a degenerate completion, not a cusp).
  double min_distance = 0.3;
};

/// The hidden cusp of one table cell (seed §3.4.3, Figure 3.14): the tee's walks start at the origin
/// heading +x, the cusp's at `scale_steps` * (cos alpha, sin alpha) heading phi; the hidden cusp is
/// the point and heading where both walks most likely arrive with the same heading (the two branches
/// of a cusp are tangent and end there from the same side), maximizing the product of the two
/// densities. A coarse grid over the window, then a pattern search from the best coarse points.
core::HiddenCuspEntry find_hidden_cusp(const WalkField& field, double alpha, double phi, double scale_steps,
                                       const MeetingSearchOptions& options = {});

}  // namespace inkshape::cusp_table
