#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/completion/figural_completion.h"

namespace inkshape::core {

/// A hidden contour's Bezier control point moved by the user (seed §3.8): piece `piece` of hidden
/// contour `hidden` of the chosen configuration, its control point 1 or 2, to `position` (canvas px).
struct ControlPointMove {
  int hidden = 0, piece = 0, control = 1;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  friend bool operator==(const ControlPointMove&, const ControlPointMove&) = default;
};

/// Applies the moves to configuration `alternative` of a completion, in order, checks the moved
/// contours against Rules 1-5 (seed §3.4.3) and glues and labels the drawing again (§3.4.4), which
/// must pass Huffman's rules. Only the moved contours are checked again; the completion of the
/// other pairs is kept as it was. Throws InvalidInput naming the rule a move breaks (the user's
/// point snaps back) or a control point that does not exist.
void apply_control_point_moves(FiguralCompletion& completion, int alternative,
                               const std::vector<ControlPointMove>& moves, const HiddenContourOptions& options = {});

/// Every control point the user may move in a configuration (seed §3.8), where it is now: points 1
/// and 2 of each Bezier piece of each hidden contour (the end points stay on their junctions). These
/// are the handles a viewer shows.
std::vector<ControlPointMove> movable_control_points(const CompletionConfiguration& configuration);

/// The control point as messages name it: "control point 1 of piece 2 of hidden contour 1".
std::string describe(const ControlPointMove& move);

/// `moves` with `move` appended; an earlier move of the same control point is dropped, so a point
/// moved again keeps its last position only.
std::vector<ControlPointMove> with_move(const std::vector<ControlPointMove>& moves, const ControlPointMove& move);

}  // namespace inkshape::core
