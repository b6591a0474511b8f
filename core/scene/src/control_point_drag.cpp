#include "inkshape/core/scene/control_point_drag.h"

#include <limits>

#include "inkshape/core/contour/control_points.h"

namespace inkshape::core {

// seed §3.8.
std::optional<ControlPointDrag> ControlPointDrag::begin(const Scene& scene, PartId part, const Eigen::Vector2d& at,
                                                        const ContourModelling& m, double radius) {
  const ContourPayload* payload = scene.contains(part) ? scene.part(part).contour() : nullptr;
  if (!payload) return std::nullopt;
  ControlPointDrag d;
  d.part_ = part;
  d.payload_ = *payload;
  d.canvas_ = m.canvas;
  d.options_ = m.contour;
  d.options_.alternative = payload->alternative;
  d.completion_ = complete_figure({m.canvas, Mode::contour, payload->strokes}, m.contour.completion);
  FiguralCompletion now = d.completion_;
  apply_control_point_moves(now, payload->alternative, payload->moves, m.contour.completion.hidden);
  d.configuration_ = now.configurations.at(static_cast<std::size_t>(payload->alternative));
  double best = std::numeric_limits<double>::infinity();
  for (const ControlPointMove& c : movable_control_points(d.configuration_)) {
    const double distance = (c.position - at).norm();
    if (distance < best) {
      best = distance;
      d.start_ = c;
    }
  }
  if (best > radius) return std::nullopt;
  d.point_ = d.start_;
  return d;
}

// seed §3.8: the stages a moved control point reaches, as the session's rebuild runs them.
Mesh ControlPointDrag::move_to(const Eigen::Vector2d& position) {
  ControlPointMove moved = point_;
  moved.position = position;
  ContourSurfaceOptions o = options_;
  o.moves = with_move(payload_.moves, moved);
  FiguralCompletion f = completion_;
  apply_control_point_moves(f, o.alternative, o.moves, o.completion.hidden);
  const CompletionConfiguration& c = f.configurations[static_cast<std::size_t>(o.alternative)];
  const ContourSurface surface = surface_from_labeled_drawing(c.drawing, canvas_, o);
  point_ = moved;
  configuration_ = c;
  return surface.mesh.transformed(Eigen::Isometry3d(Eigen::Translation3d(-payload_.built_at)));
}

std::optional<op::MoveControlPoint> ControlPointDrag::finish() const {
  if (point_.position == start_.position) return std::nullopt;
  return op::MoveControlPoint{part_, point_};
}

}  // namespace inkshape::core
