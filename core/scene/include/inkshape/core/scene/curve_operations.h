#pragma once

#include <string_view>

#include "inkshape/core/curves/redraw.h"
#include "inkshape/core/scene/blob_operations.h"
#include "inkshape/core/scene/session_state.h"
#include "inkshape/core/sketch/stroke.h"

namespace inkshape::core {

/// Curves-mode operations (seed chapter 5). `part = kNoPart` means "the selected part".
namespace op {
struct CurveStroke {
  static constexpr std::string_view name = "curve";
  Stroke stroke;  // a backbone drawn in the current view
};
struct Redraw {
  static constexpr std::string_view name = "redraw";
  PartId part = kNoPart;
  Stroke stroke;  // the curve drawn again from the current view
  RedrawMatching matching = RedrawMatching::monotone;
};
struct MovePoint {
  static constexpr std::string_view name = "move_point";
  PartId part = kNoPart;
  int point = 0, last = -1;  // the point dragged, and the last of the segment moved with it (-1: just it)
  Eigen::Vector2d to = Eigen::Vector2d::Zero();  // where the current view puts the dragged point (canvas px)
};
struct TranslateCurve {
  static constexpr std::string_view name = "translate_curve";
  PartId part = kNoPart;
  int point = 0;  // the point dragged; the whole curve follows along its epipolar lines
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
};
struct Shear {
  static constexpr std::string_view name = "shear";
  PartId part = kNoPart;
  int point = 0;  // an interior point dragged along its epipolar line; the ends stay
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
};
struct CrossSectionOp {
  static constexpr std::string_view name = "cross_section";
  PartId part = kNoPart;
  int point = 0;  // the curve point whose normal plane the section is drawn on
  Stroke stroke;  // drawn in the current view, onto that plane
};
struct Cylinder {
  static constexpr std::string_view name = "cylinder";
  PartId part = kNoPart;
  /// Without sections: the tube's radius where the pen pressed hardest (world units); the pen's
  /// pressure along the backbone sets it elsewhere (beyond the seed).
  double radius = 0.25;
  double end_scale = 1;  // one section: its scale at the curve's end (1: the same all along)
};
}  // namespace op

/// Adds a curve drawn in the current view (seed §5.1.2 step 1): the stroke on the plane through
/// the origin facing the eye, with its pressure; the curve is selected, and attached to the part
/// its tube overlaps most (seed §4.3.2's rule, as a blob is), so a tail drawn from a body is the
/// body's child. Throws InvalidInput for a stroke of fewer than two distinct points.
void apply_operation(const op::CurveStroke& o, SessionState& s, const BlobModelling& m, OperationResult& r);
/// Redraws a curve from the current view along its epipolar lines (seed §5.1.2 steps 3-4,
/// redraw_curve); the current view becomes the one it was last drawn in. Throws InvalidOperation
/// for a part that is not a curve, InvalidInput for a stroke that matches none of its points or a
/// view too like the one it was drawn in.
void apply_operation(const op::Redraw& o, SessionState& s, OperationResult& r);
/// Moves a point of a curve, or the segment from it to `last`, along the epipolar lines of the view
/// it was drawn in (seed §5.1.2, move_along_sight_lines). Throws InvalidOperation for a part that is
/// not a curve, InvalidInput for points that do not exist or views too alike.
void apply_operation(const op::MovePoint& o, SessionState& s, OperationResult& r);
/// Translates a whole curve along its epipolar lines (seed §5.1.2). Throws as MovePoint.
void apply_operation(const op::TranslateCurve& o, SessionState& s, OperationResult& r);
/// The seed's shear (§5.1.2, shear_curve). Throws InvalidOperation for a part that is not a curve,
/// InvalidInput for an end point, a point that does not exist or a shear without a plane.
void apply_operation(const op::Shear& o, SessionState& s, OperationResult& r);
/// Adds a cross-section (seed §5.1.3): the stroke projected from the current view onto the plane
/// normal to the curve at the point, in that point's Bishop frame; a second section at the same
/// point replaces the first. Throws InvalidInput for a point that does not exist, a plane seen
/// edge-on, or a section that is not star-shaped around the curve.
void apply_operation(const op::CrossSectionOp& o, SessionState& s, OperationResult& r);
/// Makes the curve a generalized cylinder (seed §5.1.3) and that a blob (seed §4.2's mesh to
/// implicit conversion), in place: same id and place in the hierarchy, so it can be moved, merged
/// and parented like any blob. Throws InvalidOperation for a part that is not a curve, InvalidInput
/// for a radius that is not positive, NumericalFailure when the fit fails.
void apply_operation(const op::Cylinder& o, SessionState& s, const BlobModelling& m, OperationResult& r);

}  // namespace inkshape::core
