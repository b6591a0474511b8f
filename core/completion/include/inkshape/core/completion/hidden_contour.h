#pragma once

#include <optional>
#include <string>
#include <vector>

#include "inkshape/core/completion/completion_energy.h"
#include "inkshape/core/completion/contour_junctions.h"
#include "inkshape/core/completion/hidden_cusp_table.h"

namespace inkshape::core {

/// Why a pair of endpoints cannot be joined (seed §3.4.3, "Checking the consistency of the
/// pairing", Figure 3.16); `orientation` is ours: a hidden contour must run from an endpoint where a
/// visible contour ends to one where another starts, or the surface would change sides.
enum class PairRule {
  ok,
  orientation,
  rule1_tee_side,
  rule2_cusp_side,
  rule3_cusp_direction,
  rule4_crosses_visible,
  rule5_crosses_hidden
};

/// A short name for reports and errors ("rule 2 (cusp side)").
std::string pair_rule_name(PairRule rule);

/// The hidden contour completing one pair of endpoints, oriented like the visible contours (surface
/// on the left): from the endpoint `from` where a visible contour ends to `to` where one starts. One
/// Bezier piece, or two through a hidden cusp for a tee/cusp pair (Figure 3.13).
struct HiddenContour {
  int from = -1, to = -1;  // endpoint indices in ContourJunctions::endpoints
  std::vector<CubicBezier> pieces;
  std::vector<int> labels;  // Huffman depth of each piece (seed §3.4.4)
  std::optional<HiddenCusp> hidden_cusp;
  double energy = 0;
  /// The pieces sampled into one polyline (samples_per_piece segments each).
  std::vector<Eigen::Vector2d> polyline(int samples_per_piece = 32) const;
};

struct HiddenContourOptions {
  CompletionEnergyOptions energy;
  /// Crossings closer than this to the contour's own endpoints are where it starts or ends, not
  /// crossings (its first segment leaves a tee across the occluding contour, a cusp tangent to its
  /// visible branch).
  double endpoint_clearance_px = 6.0;
  int samples_per_piece = 32;
  /// Ours (docs/contour_labels.md §3.4): a pair whose contour breaks Rule 2, 3 or 4 is completed
  /// again with each end's direction turned by up to this (radians; 0: not at all), as far as a hand
  /// may have turned the stroke's end, and the least-energy contour that passes is kept.
  double direction_tolerance = 0;
};

/// The candidate hidden contour for two endpoints and the first rule it breaks (`ok` when none):
/// orientation, Rules 1-3 at both ends, Rule 4 against every visible contour (seed §3.4.3). For a
/// tee and a cusp the hidden cusp comes from `table` (rotated, translated and scaled, §3.4.3) and the
/// energy is E_curve of the union of the two pieces plus each piece's endpoint term; otherwise it is
/// completion_energy(). Labels: tee-tee 2, cusp-cusp 1, tee-hidden cusp 2, cusp-hidden cusp 1 (§3.4.4).
/// With a direction_tolerance, a contour that breaks Rule 2, 3 or 4 is shaped again within it.
struct PairCompletion {
  HiddenContour contour;
  PairRule rule = PairRule::ok;
};
PairCompletion complete_pair(const ContourJunctions& junctions, int a, int b, const HiddenCuspTable& table,
                             const HiddenContourOptions& options = {});

/// The first of Rules 1-4 (seed §3.4.3) that a hidden contour as it stands breaks, `ok` when none:
/// the checks complete_pair makes, for a contour whose control points the user moved (§3.8).
PairRule check_hidden_contour(const ContourJunctions& junctions, const HiddenContour& contour,
                              const HiddenContourOptions& options = {});

/// The point of a hidden piece the rules look at near one of its ends: a quarter of the way from it
/// (our reading of the seed's "Bezier point closest to" the endpoint, Figure 3.16).
Eigen::Vector2d rule_probe(const CubicBezier& piece, bool at_start);

/// Rules 2 and 3 (seed §3.4.3) at a visible cusp whose completion leaves along `direction`: the
/// hidden branch's probe point lies on `side` (as the user sees the canvas), by at least `margin`,
/// of the visible branch, whose point level with the probe is `abreast` (the branch curves: its
/// tangent line is not the branch), and ahead of the cusp, not past its tip. The table tool holds
/// its hidden cusps to the same test, against the tangent line (abreast = cusp).
PairRule cusp_branch_rule(const Eigen::Vector2d& cusp, const Eigen::Vector2d& direction, BranchSide side,
                          const Eigen::Vector2d& probe, const Eigen::Vector2d& abreast, double margin = 0.0);

/// Rule 5 (seed §3.4.3): whether two hidden contours cross (away from endpoints they share).
bool hidden_contours_cross(const HiddenContour& a, const HiddenContour& b, const ContourJunctions& junctions,
                           const HiddenContourOptions& options = {});

}  // namespace inkshape::core
