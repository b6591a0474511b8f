#pragma once

#include <chrono>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/blob.h"
#include "inkshape/core/hierarchy.h"
#include "inkshape/core/part_motion.h"
#include "inkshape/core/scene.h"
#include "inkshape/core/sketch.h"
#include "inkshape/core/view.h"

namespace inkshape::core {

/// Session operations (seed §4.1). Parts are named by id; ids are assigned in order, so a replay
/// of the same operations names the same parts. `part = kNoPart` means "the selected part".
namespace op {
struct StrokeOp { Stroke stroke; };                           // inflate a closed stroke into a blob
struct ViewOp { Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); };  // set the camera
struct Select { PartId part = kNoPart; };
struct Translate {
  PartId part = kNoPart;
  double dx = 0, dy = 0;       // canvas pixels
  bool ground = false;         // drag the shadow (xz plane) instead of the view plane
  Eigen::Vector2d from{0, 0};  // ground drags: the canvas point the drag starts at
};
struct Rotate {
  PartId part = kNoPart;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // world
  double angle_deg = 0;
  Pivot pivot = Pivot::centre_of_mass;
};
struct Symmetrize { PartId part = kNoPart; };                 // the parent whose children are mirrored
struct Merge { std::vector<PartId> parts; };
struct MergeGuided { PartId first = kNoPart, second = kNoPart; Stroke guide; };
struct Oversketch { PartId part = kNoPart; Stroke target; };
struct Delete { PartId part = kNoPart; };
struct Undo {};
struct Redo {};
}  // namespace op

using Operation = std::variant<op::StrokeOp, op::ViewOp, op::Select, op::Translate, op::Rotate, op::Symmetrize,
                               op::Merge, op::MergeGuided, op::Oversketch, op::Delete, op::Undo, op::Redo>;

/// The operation's name as the session document spells it.
std::string operation_name(const Operation& op);

struct SessionOptions {
  Canvas canvas;
  BlobOptions blobs;
  HierarchyOptions hierarchy;
  std::size_t max_undo = 200;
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
};

/// The blob modelling session: applies operations to a scene with undo and redo. Every operation
/// either succeeds or throws (InvalidInput, InvalidOperation, NumericalFailure) leaving the scene,
/// view, selection and history exactly as they were.
class Session {
 public:
  explicit Session(SessionOptions options = {});

  OperationResult apply(const Operation& op);
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }

  const Scene& scene() const { return state_.scene; }
  const View& view() const { return state_.view; }
  PartId selected() const { return state_.selected; }
  const SessionOptions& options() const { return options_; }
  /// Every operation applied successfully, in order (undo and redo included): saving this and
  /// replaying it rebuilds the same scene.
  const std::vector<Operation>& log() const { return log_; }

 private:
  struct State {
    Scene scene;
    View view;
    PartId selected = kNoPart;
  };
  PartId resolve(PartId part, const State& s) const;
  OperationResult run(const Operation& op, State& s);

  SessionOptions options_;
  State state_;
  std::vector<State> undo_, redo_;
  std::vector<Operation> log_;
};

}  // namespace inkshape::core
