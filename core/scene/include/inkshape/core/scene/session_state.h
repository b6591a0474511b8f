#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/scene/hierarchy.h"
#include "inkshape/core/scene/scene.h"
#include "inkshape/core/sketch/camera.h"
#include "inkshape/core/sketch/sketch.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// What a session's operations act on: the scene, the camera and the selection. A value: the
/// session keeps one per undo step, and parts share their shapes, so each costs only what its
/// operation changed.
struct SessionState {
  Scene scene;
  View view;
  PartId selected = kNoPart;
  Mode mode = Mode::blobs;  // what a pen stroke does (seed ch. 3, 4, 5)
  /// The camera's projection (seed §5.1.2 step 1); the view holds its orientation and canvas.
  Projection projection = Projection::orthographic;
  double eye_distance = 20.0;  // world units, perspective
  Camera camera() const { return {view, projection, eye_distance}; }
  std::vector<Stroke> contour_strokes;  // contour mode: the visible contours drawn since the last completion
};

/// What one operation did: for the report, the log and the viewer's flash.
struct OperationResult {
  std::string operation;
  std::vector<PartId> created;
  std::vector<PartId> removed;
  ParentChoice parent;  // for strokes: the inferred parent
  double milliseconds = 0;
  /// Stage timings of a stroke: fit, polygonize, hierarchy (milliseconds).
  std::vector<std::pair<std::string, double>> stages;
  /// What the user should see about it, when there is something to say (a contour drawing's
  /// completion: its tees, cusps and configurations, or why it cannot be completed yet).
  std::string message;
  /// A contour stroke: the drawing in progress as completed with it (null when it cannot be yet),
  /// for what shows it (the daemon's overlay) to use rather than complete it again.
  std::shared_ptr<const FiguralCompletion> completion;
};

/// The part an operation names, kNoPart meaning the selected one. Throws InvalidOperation when
/// nothing is selected or the part does not exist.
PartId resolve_part(PartId part, const SessionState& state);

}  // namespace inkshape::core
