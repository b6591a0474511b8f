#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "inkshape/core/scene/session.h"  // Operation
#include "inkshape/core/sketch/camera.h"
#include "inkshape/core/sketch/stroke.h"

namespace inkshape::host {

/// A point of a curve part, as the pen picks it.
struct CurvePoint {
  core::PartId part = core::kNoPart;
  int point = 0;  // from 0
  friend bool operator==(const CurvePoint&, const CurvePoint&) = default;
};

/// How far off a redraw from the view may be expected to come out (a fraction of the curve's
/// length, core/curves/redraw_confidence.h) for a stroke to redraw the curve: from a view nearer the
/// one it was drawn in, the epipolar lines cross the stroke too glancingly, and the status line
/// says to turn further. 2.5 % keeps a hand's redraw within 2 % on the test curves (docs/curves.md §3d).
inline constexpr double kRedrawMaxExpectedError = 0.025;
/// How near the curve's image (canvas px) a tap or a barrel drag must begin to take a point of it.
inline constexpr double kCurvePickRadius = 12;

/// The curve point whose image in `camera` is nearest canvas point `at`, within `radius` px; the
/// selected part's points first, so a tap near the curve being modelled takes it.
std::optional<CurvePoint> curve_point_at(const core::Scene& scene, core::PartId selected, const core::Camera& camera,
                                         const Eigen::Vector2d& at, double radius = kCurvePickRadius);

/// The angle between two cameras' look directions, degrees.
double degrees_between(const core::Camera& a, const core::Camera& b);

/// What the next tip stroke does in curves mode (seed §5.1.2-5.1.3).
struct NextCurveStroke {
  enum class Kind { backbone, redraw, cross_section };
  Kind kind = Kind::backbone;
  CurvePoint on;  // redraw: the curve; cross_section: the curve and the point; backbone: the selected curve, if any
  double expected_error = 0;  // redraw, or a backbone with a curve selected: a redraw's expected error from here
};

/// The meaning of the next stroke drawn in `camera`: a cross-section on the plane normal to the curve at `section_at`
/// when a tap picked one; else a redraw of the selected curve when a redraw from this view is
/// expected within kRedrawMaxExpectedError; else a new backbone.
NextCurveStroke next_curve_stroke(const core::Scene& scene, core::PartId selected, const core::Camera& camera,
                                  const std::optional<CurvePoint>& section_at);

/// The status line's words for it ("next stroke: ...").
std::string describe(const NextCurveStroke& next);

/// The session operation a tip stroke makes.
core::Operation curve_stroke_operation(const NextCurveStroke& next, core::Stroke stroke);

/// The operation of a barrel drag from `from` to `to` that began on point `p` of a curve (seed
/// §5.1.2's editing, along the epipolar lines of the view it was last drawn in): an interior point
/// shears the curve, with its ends fixed; an end point moves alone.
core::Operation curve_drag_operation(const core::Session& session, const CurvePoint& p, const Eigen::Vector2d& to);

/// The curve's world points as that drag, seen in `camera`, leaves them: the same edit, for the
/// preview while the pen moves. Throws as the edits do (views too alike, a shear without a plane).
std::vector<Eigen::Vector3d> dragged_curve(const core::Scene& scene, const CurvePoint& p, const core::Camera& camera,
                                           const Eigen::Vector2d& to);

}  // namespace inkshape::host
