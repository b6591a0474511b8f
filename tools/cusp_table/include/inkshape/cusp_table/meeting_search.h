#pragma once

#include "inkshape/core/completion/hidden_cusp_table.h"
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
  /// Measured against the surfaces' own hidden cusps (FiguralCompletion.HiddenCuspsLieNearTheSurfacesOwn):
  /// 0.3 / 0.5 / 0.7 give mean errors of 0.55 / 0.50 / 0.45 pair distances, with 24% / 50% / 64% of
  /// the cells on the boundary; we keep 0.3, where the walks and not the bound decide most cells.
  double min_distance = 0.3;
  /// Ours: the hidden piece between the cusp and the hidden cusp, as the core builds it (a Bezier,
  /// seed §3.4.3), passes Rules 2 and 3 with its probe point this far (normalized) on the branch
  /// side. The densities alone put the meeting where both walks are likeliest, which for a cusp
  /// close behind its tee is on the visible branch itself: a completion that breaks Rule 2.
  double branch_margin = 0.02;
};

/// The hidden cusp of one table cell (seed §3.4.3, Figure 3.14): the tee's walks start at the origin
/// heading +x, the cusp's at `scale_steps` * (cos alpha, sin alpha) heading phi; the hidden cusp is
/// the point and heading where both walks most likely arrive with the same heading (the two branches
/// of a cusp are tangent and end there from the same side), maximizing the product of the two
/// densities. The cusp's walks are those that leave it toward +y of phi (WalkSet::positive_side):
/// the table is for hidden branches on that side, the other side is its mirror image. Only meetings
/// whose hidden piece at the cusp passes Rules 2 and 3 count (MeetingSearchOptions::branch_margin). A coarse grid over
/// the window, then a pattern search from the best coarse points.
core::HiddenCuspEntry find_hidden_cusp(const WalkField& field, double alpha, double phi, double scale_steps,
                                       const MeetingSearchOptions& options = {});

}  // namespace inkshape::cusp_table
