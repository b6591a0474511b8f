#pragma once

#include <string_view>

#include <Eigen/Core>

#include "inkshape/core/scene/part_motion.h"
#include "inkshape/core/scene/session_state.h"

namespace inkshape::core {

/// Operations on the scene in every mode (seed §4.1): camera, selection, moving and deleting
/// parts, undo and redo. `part = kNoPart` means "the selected part". Each names itself as the
/// session document spells it.
namespace op {
struct ViewOp {
  static constexpr std::string_view name = "view";
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // world to view
  Projection projection = Projection::orthographic;        // seed §5.1.2 step 1
  double eye_distance = 20.0;                              // world units, perspective
};
struct Select {
  static constexpr std::string_view name = "select";
  PartId part = kNoPart;
};
struct Translate {
  static constexpr std::string_view name = "translate";
  PartId part = kNoPart;
  double dx = 0, dy = 0;       // canvas pixels
  bool ground = false;         // drag the shadow (xz plane) instead of the view plane
  Eigen::Vector2d from{0, 0};  // ground drags: the canvas point the drag starts at
};
struct Rotate {
  static constexpr std::string_view name = "rotate";
  PartId part = kNoPart;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  // world
  double angle_deg = 0;
  Pivot pivot = Pivot::centre_of_mass;
};
struct Delete {
  static constexpr std::string_view name = "delete";
  PartId part = kNoPart;  // its children move to its parent
};
struct Undo {
  static constexpr std::string_view name = "undo";
};
struct Redo {
  static constexpr std::string_view name = "redo";
};
}  // namespace op

/// Sets the camera. Throws InvalidInput for a matrix that is not a rotation, or a perspective eye
/// within 1 world unit of the origin.
void apply_operation(const op::ViewOp& o, SessionState& s, OperationResult& r);
/// Selects a part (kNoPart: nothing). Throws InvalidOperation for an unknown part.
void apply_operation(const op::Select& o, SessionState& s, OperationResult& r);
/// Drags a part and its children in the view plane or along the ground. Throws InvalidInput for
/// a non-finite drag, InvalidOperation for an unknown part.
void apply_operation(const op::Translate& o, SessionState& s, OperationResult& r);
/// Rotates a part and its children about its pivot. Throws InvalidOperation for an unknown part,
/// a zero axis or a non-finite angle.
void apply_operation(const op::Rotate& o, SessionState& s, OperationResult& r);
/// Deletes a part. Throws InvalidOperation for an unknown part.
void apply_operation(const op::Delete& o, SessionState& s, OperationResult& r);

}  // namespace inkshape::core
