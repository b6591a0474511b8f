#pragma once

#include <string>
#include <variant>
#include <vector>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/scene/blob_operations.h"
#include "inkshape/core/scene/contour_operations.h"
#include "inkshape/core/scene/curve_operations.h"
#include "inkshape/core/scene/hierarchy.h"
#include "inkshape/core/scene/scene.h"
#include "inkshape/core/scene/scene_operations.h"
#include "inkshape/core/scene/session_state.h"
#include "inkshape/core/scene/silhouette_cache.h"
#include "inkshape/core/sketch/sketch.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// Every session operation: the scene-wide ones (scene_operations.h) and each modelling
/// system's (blob_operations.h, contour_operations.h; the curves system adds its own here). Parts are named
/// by id; ids are assigned in order, so a replay of the same operations names the same parts.
using Operation =
    std::variant<op::ViewOp, op::Select, op::Translate, op::Rotate, op::Delete, op::Undo, op::Redo, op::StrokeOp,
                 op::Symmetrize, op::Merge, op::MergeGuided, op::Oversketch, op::ModeOp, op::ContourStroke,
                 op::Complete, op::ChooseAlternative, op::MoveControlPoint, op::CurveStroke, op::Redraw, op::MovePoint,
                 op::TranslateCurve, op::Shear, op::CrossSectionOp, op::Cylinder>;

/// The operation's name as the session document spells it.
std::string operation_name(const Operation& op);

struct SessionOptions {
  Canvas canvas;
  BlobOptions blobs;
  HierarchyOptions hierarchy;
  ContourSurfaceOptions contour;
  std::size_t max_undo = 200;
};

/// A modelling session (seed §4.1): applies operations to a scene with undo and redo. Every
/// operation either succeeds or throws (InvalidInput, InvalidOperation, NumericalFailure)
/// leaving the scene, view, selection and history exactly as they were. Undo states share the
/// parts an operation did not change, so a long session's history costs only what changed.
class Session {
 public:
  explicit Session(SessionOptions options = {});

  /// Applies one operation and records it in the log. Throws as described above; undo and redo
  /// with nothing to undo or redo throw InvalidOperation.
  OperationResult apply(const Operation& op);
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }

  const Scene& scene() const { return state_.scene; }
  const View& view() const { return state_.view; }
  /// The current view with its projection (seed §5.1.2 step 1).
  Camera camera() const { return state_.camera(); }
  PartId selected() const { return state_.selected; }
  Mode mode() const { return state_.mode; }
  /// Contour mode: the visible contours drawn since the last completion.
  const std::vector<Stroke>& contour_strokes() const { return state_.contour_strokes; }
  const SessionOptions& options() const { return options_; }
  /// Every operation applied successfully, in order (undo and redo included): saving this and
  /// replaying it rebuilds the same scene.
  const std::vector<Operation>& log() const { return log_; }

 private:
  OperationResult run(const Operation& op, SessionState& s) const;

  SessionOptions options_;
  SessionState state_;
  std::vector<SessionState> undo_, redo_;
  std::vector<Operation> log_;
  /// The parts' silhouettes for the next stroke's parent search; a cache, so run() stays const.
  mutable SilhouetteCache silhouettes_;
};

}  // namespace inkshape::core
