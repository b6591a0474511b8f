#pragma once

#include <string_view>

#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/scene/session_state.h"
#include "inkshape/core/sketch/sketch.h"
#include "inkshape/core/sketch/stroke.h"

namespace inkshape::core {

/// Contour-mode operations (seed chapter 3) and the mode switch. `part = kNoPart` means "the
/// selected part".
namespace op {
struct ModeOp {
  static constexpr std::string_view name = "mode";
  Mode mode = Mode::blobs;
};
struct ContourStroke {
  static constexpr std::string_view name = "contour_stroke";
  Stroke stroke;  // a visible contour, the surface on its left (docs/contour_labels.md §1.1)
};
struct Complete {
  static constexpr std::string_view name = "complete";
  int alternative = 0;  // the completion configuration, 0 the best (seed §3.8)
};
struct ChooseAlternative {
  static constexpr std::string_view name = "choose_alternative";
  PartId part = kNoPart;  // a contour-surface part
  int alternative = 0;
};
struct MoveControlPoint {
  static constexpr std::string_view name = "move_control_point";
  PartId part = kNoPart;  // a contour-surface part
  ControlPointMove move;  // a hidden contour's control point, in its current completion
};
}  // namespace op

/// What contour-mode operations are modelled with.
struct ContourModelling {
  const Canvas& canvas;
  const ContourSurfaceOptions& contour;
};

/// Switches what a pen stroke does; the drawing in progress and the scene stay.
void apply_operation(const op::ModeOp& o, SessionState& s, const ContourModelling& m, OperationResult& r);
/// Adds a visible contour to the drawing in progress and completes the drawing at once (seed
/// §3.4), saying in the result what the completion found or why the drawing cannot be completed
/// yet (a drawing in progress often cannot). Throws InvalidInput for a degenerate stroke.
void apply_operation(const op::ContourStroke& o, SessionState& s, const ContourModelling& m, OperationResult& r);
/// Builds the drawing in progress into a contour-surface part (seed §3.5-3.7), selects it and starts
/// a new drawing. Throws InvalidOperation when nothing is drawn, UncompletableDrawing (an
/// InvalidInput) with the completion's reason, InvalidInput for an alternative that does not exist,
/// NumericalFailure when a solve fails.
void apply_operation(const op::Complete& o, SessionState& s, const ContourModelling& m, OperationResult& r);
/// Rebuilds a contour-surface part from another completion of its drawing (seed §3.8), in place:
/// same id, placement and place in the hierarchy. Throws InvalidOperation for a part that is not a
/// contour surface, InvalidInput for an alternative that does not exist.
void apply_operation(const op::ChooseAlternative& o, SessionState& s, const ContourModelling& m, OperationResult& r);
/// Moves a hidden contour's Bezier control point (seed §3.8) and rebuilds the part in place; the
/// other pairs' completion is kept. A position that breaks one of Rules 1-5 or Huffman's rules
/// throws InvalidInput naming it, and the part stays as it was (the point snaps back). Throws
/// InvalidOperation for a part that is not a contour surface.
void apply_operation(const op::MoveControlPoint& o, SessionState& s, const ContourModelling& m, OperationResult& r);

}  // namespace inkshape::core
