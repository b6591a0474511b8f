#pragma once

#include <vector>

namespace inkshape::core {

struct SightLineDepthOptions {
  /// How far along the curve the smoothing reaches (canvas px as the view it was drawn in sees it):
  /// noise shorter than this is damped, shapes longer are kept. redraw_curve turns it into points.
  double window_px = 12;
  double window = 4;  // the same in curve points: the fit's stiffness is window^4 per unit weight
};

/// The depths along a curve's sight lines (one parameter per point, world units) from a redraw's
/// matches (docs/curves.md §3c, seed §5.2's "both drawings as evidence"): minimizes
/// sum_j w_j (t_j - m_j)^2 + window^4 sum_j (t_(j-1) - 2 t_j + t_(j+1))^2, where m_j is what the
/// match says and w_j in [0, 1] how much it says (0 for a point the stroke did not match). Points
/// without a match take the smooth continuation of their neighbours' depths. Needs at least two
/// weighted matches (returns the measured depths unchanged otherwise); throws NumericalFailure when
/// the system cannot be solved.
std::vector<double> fit_sight_line_depths(const std::vector<double>& measured, const std::vector<double>& weight,
                                          const SightLineDepthOptions& options = {});

}  // namespace inkshape::core
