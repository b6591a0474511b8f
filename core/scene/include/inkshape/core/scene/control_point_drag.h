#pragma once

#include <optional>

#include <Eigen/Core>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/scene/contour_operations.h"
#include "inkshape/core/scene/scene.h"

namespace inkshape::core {

/// A hidden contour's control point dragged live (seed §3.8). The figural completion of the part's
/// drawing is made once, when the drag begins; each new position then redoes only what a moved
/// control point reaches: its rules and the drawing's labels (apply_control_point_moves), and the
/// surface from the triangulation on, since the moved contour is one of the triangulation's
/// constraints (docs/contour_surfaces.md). The completion of the other pairs is never redone. The
/// session sees one MoveControlPoint when the drag ends (finish), so one undo takes back the drag,
/// and its rebuild gives the mesh the last preview showed.
class ControlPointDrag {
 public:
  /// Starts dragging the control point of contour-surface part `part` nearest `at` (canvas px), if
  /// one lies within `radius` px; nullopt when none does or the part is not a contour surface.
  static std::optional<ControlPointDrag> begin(const Scene& scene, PartId part, const Eigen::Vector2d& at,
                                               const ContourModelling& modelling, double radius = 8);

  /// The part's surface with the point at `position`, in the part's frame. A position that breaks
  /// one of Rules 1-5 or Huffman's rules throws InvalidInput naming it, and the drag keeps its last
  /// valid position (the point snaps back); NumericalFailure when a solve fails.
  Mesh move_to(const Eigen::Vector2d& position);

  /// The operation that puts the drag in the session: the point at its last valid position;
  /// nullopt when no position was valid, or the point is where it started.
  std::optional<op::MoveControlPoint> finish() const;

  PartId part() const { return part_; }
  /// The dragged point at its last valid position.
  const ControlPointMove& point() const { return point_; }
  /// The part's completion configuration with the point there (for the overlay).
  const CompletionConfiguration& configuration() const { return configuration_; }

 private:
  ControlPointDrag() = default;
  PartId part_ = kNoPart;
  ContourPayload payload_;
  Canvas canvas_;
  ContourSurfaceOptions options_;
  FiguralCompletion completion_;  // of the drawing, before any move
  ControlPointMove start_, point_;
  CompletionConfiguration configuration_;
};

}  // namespace inkshape::core
