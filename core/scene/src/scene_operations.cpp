#include "inkshape/core/scene/scene_operations.h"

#include <cmath>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

void apply_operation(const op::ViewOp& o, SessionState& s, OperationResult&) {
  const Eigen::Matrix3d& m = o.rotation;
  if (!m.allFinite() || (m * m.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || m.determinant() < 0)
    throw InvalidInput("view rotation is not a rotation matrix");
  if (o.projection == Projection::perspective && !(o.eye_distance > 1))
    throw InvalidInput("a perspective eye must be more than 1 world unit from the origin");
  s.view.rotation = m;
  s.projection = o.projection;
  s.eye_distance = o.eye_distance;
}

void apply_operation(const op::Select& o, SessionState& s, OperationResult&) {
  s.selected = o.part == kNoPart ? kNoPart : resolve_part(o.part, s);
}

void apply_operation(const op::Translate& o, SessionState& s, OperationResult&) {
  const PartId id = resolve_part(o.part, s);
  if (!std::isfinite(o.dx) || !std::isfinite(o.dy)) throw InvalidInput("translation is not finite");
  if (o.ground) {
    const double ground_y = s.scene.world_mesh(id).bounds().first.y();
    translate_part(s.scene, id, ground_drag(s.view, o.from, o.from + Eigen::Vector2d(o.dx, o.dy), ground_y));
  } else {
    translate_part(s.scene, id, view_plane_drag(s.view, o.dx, o.dy));
  }
}

void apply_operation(const op::Rotate& o, SessionState& s, OperationResult&) {
  rotate_part(s.scene, resolve_part(o.part, s), o.axis, o.angle_deg * M_PI / 180.0, o.pivot);
}

void apply_operation(const op::Delete& o, SessionState& s, OperationResult& r) {
  const PartId id = resolve_part(o.part, s);
  s.scene.remove(id);
  r.removed.push_back(id);
  if (s.selected == id) s.selected = kNoPart;
}

}  // namespace inkshape::core
