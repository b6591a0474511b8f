#include "inkshape/host/daemon/curve_pen.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "inkshape/core/curves/curve_edits.h"
#include "inkshape/core/curves/redraw_confidence.h"
#include "inkshape/core/scene/curve_operations.h"
#include "inkshape/core/scene/curve_parts.h"

namespace inkshape::host {

namespace {

/// The point of curve `id` nearest `at` in `camera`, and its distance (px).
std::pair<int, double> nearest_point(const core::Scene& scene, core::PartId id, const core::Camera& camera,
                                     const Eigen::Vector2d& at) {
  std::pair<int, double> best{-1, INFINITY};
  const std::vector<Eigen::Vector3d> points = core::world_curve(scene, id);
  for (std::size_t i = 0; i < points.size(); ++i) {
    try {
      const double d = (camera.project(points[i]).head<2>() - at).norm();
      if (d < best.second) best = {static_cast<int>(i), d};
    } catch (const std::exception&) {
      // Behind a perspective eye: not seen, not picked.
    }
  }
  return best;
}

bool is_curve(const core::Scene& scene, core::PartId id) {
  return id != core::kNoPart && scene.contains(id) && scene.part(id).curve() != nullptr;
}

/// An end point moves alone; an interior one shears (seed §5.1.2).
bool is_end(const core::Scene& scene, const CurvePoint& p) {
  return p.point == 0 || p.point + 1 == static_cast<int>(core::curve_payload(scene, p.part).points.size());
}

}  // namespace

std::optional<CurvePoint> curve_point_at(const core::Scene& scene, core::PartId selected, const core::Camera& camera,
                                         const Eigen::Vector2d& at, double radius) {
  std::vector<core::PartId> order{};
  if (is_curve(scene, selected)) order.push_back(selected);
  for (core::PartId id : scene.ids())
    if (id != selected && is_curve(scene, id)) order.push_back(id);
  for (core::PartId id : order) {
    const auto [point, distance] = nearest_point(scene, id, camera, at);
    if (point >= 0 && distance <= radius) return CurvePoint{id, point};
  }
  return std::nullopt;
}

double degrees_between(const core::Camera& a, const core::Camera& b) {
  const double c = std::clamp(a.view.toward_eye().dot(b.view.toward_eye()), -1.0, 1.0);
  return std::acos(c) * 180 / M_PI;
}

NextCurveStroke next_curve_stroke(const core::Scene& scene, core::PartId selected, const core::Camera& camera,
                                  const std::optional<CurvePoint>& section_at) {
  if (section_at && is_curve(scene, section_at->part)) return {NextCurveStroke::Kind::cross_section, *section_at};
  if (!is_curve(scene, selected)) return {};
  const double expected =
      core::expected_redraw_error(core::world_curve(scene, selected), core::curve_payload(scene, selected).drawn_in, camera);
  if (expected <= kRedrawMaxExpectedError) return {NextCurveStroke::Kind::redraw, {selected, 0}, expected};
  return {NextCurveStroke::Kind::backbone, {selected, 0}, expected};
}

std::string describe(const NextCurveStroke& next) {
  using K = NextCurveStroke::Kind;
  const std::string part = std::to_string(next.on.part);
  switch (next.kind) {
    case K::redraw: return "next stroke: redraw curve " + part + " along its epipolar lines";
    case K::cross_section:
      return "next stroke: a cross-section of curve " + part + " at point " + std::to_string(next.on.point + 1);
    case K::backbone: break;
  }
  if (next.on.part == core::kNoPart) return "next stroke: a new curve";
  if (!std::isfinite(next.expected_error))
    return "next stroke: a new curve; turn the view further to redraw curve " + part;
  char off[16];
  std::snprintf(off, sizeof off, "%.0f", 100 * next.expected_error);
  return "next stroke: a new curve; turn the view further to redraw curve " + part + " (from here it would be off by " +
         off + " % of its length)";
}

core::Operation curve_stroke_operation(const NextCurveStroke& next, core::Stroke stroke) {
  using K = NextCurveStroke::Kind;
  if (next.kind == K::redraw) return core::op::Redraw{next.on.part, std::move(stroke)};
  if (next.kind == K::cross_section) return core::op::CrossSectionOp{next.on.part, next.on.point, std::move(stroke)};
  return core::op::CurveStroke{std::move(stroke)};
}

core::Operation curve_drag_operation(const core::Session& session, const CurvePoint& p, const Eigen::Vector2d& to) {
  if (is_end(session.scene(), p)) return core::op::MovePoint{p.part, p.point, -1, to};
  return core::op::Shear{p.part, p.point, to};
}

std::vector<Eigen::Vector3d> dragged_curve(const core::Scene& scene, const CurvePoint& p, const core::Camera& camera,
                                           const Eigen::Vector2d& to) {
  const std::vector<Eigen::Vector3d> world = core::world_curve(scene, p.part);
  const core::Camera& drawn_in = core::curve_payload(scene, p.part).drawn_in;
  const auto i = static_cast<std::size_t>(p.point);
  if (is_end(scene, p)) return core::move_along_sight_lines(world, drawn_in, camera, i, i, i, to);
  return core::shear_curve(world, drawn_in, camera, i, to);
}

}  // namespace inkshape::host
