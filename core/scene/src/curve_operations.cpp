#include "inkshape/core/scene/curve_operations.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "inkshape/core/blobs/mesh_conversion.h"
#include "inkshape/core/curves/bishop_frames.h"
#include "inkshape/core/curves/curve_edits.h"
#include "inkshape/core/curves/generalized_cylinder.h"
#include "inkshape/core/geometry/polyline.h"
#include "inkshape/core/scene/curve_parts.h"
#include "inkshape/core/scene/hierarchy.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

constexpr double kCurveSpacingPx = 4.0;  // a backbone's points, this far apart on the canvas
constexpr int kSectionSamples = 64;

std::vector<Eigen::Vector2d> canvas_points(const Stroke& stroke) {
  std::vector<Eigen::Vector2d> p;
  for (const StrokePoint& q : stroke.points)
    if (p.empty() || (Eigen::Vector2d(q.x, q.y) - p.back()).norm() > 1e-9) p.emplace_back(q.x, q.y);
  return p;
}

/// The stroke's pressure at each of `points` (the stroke resampled): that of the stroke's nearest
/// point, searched forward from the last one found; 1 for a stroke without pressure.
std::vector<double> pressure_at(const Stroke& stroke, const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> out;
  if (!stroke.has_pressure) return std::vector<double>(points.size(), 1.0);
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) {
    double best = 1e300;
    for (std::size_t i = k; i < stroke.points.size() && i < k + 64; ++i) {
      const double d = (Eigen::Vector2d(stroke.points[i].x, stroke.points[i].y) - p).squaredNorm();
      if (d < best) std::tie(best, k) = std::pair(d, i);
    }
    out.push_back(std::clamp(stroke.points[k].pressure, 0.0, 1.0));
  }
  return out;
}

/// Seed §4.3.2 for a new curve: the part (other than it) its tube overlaps most becomes its parent.
/// The other parts keep their shapes and places in the copy, so the session's silhouettes serve.
void attach_by_overlap(SessionState& s, PartId id, const BlobModelling& m, OperationResult& r) {
  Scene others = s.scene;
  others.remove(id);
  r.parent = choose_parent(others, s.scene.world_mesh(id), s.view, m.hierarchy, m.silhouettes);
  if (r.parent.parent != kNoPart) s.scene.reparent(id, r.parent.parent);
}

}  // namespace

// seed §5.1.2 step 1.
void apply_operation(const op::CurveStroke& o, SessionState& s, const BlobModelling& m, OperationResult& r) {
  const std::vector<Eigen::Vector2d> raw = canvas_points(o.stroke);
  if (raw.size() < 2) throw InvalidInput("a curve needs a stroke of at least two distinct points");
  const std::vector<Eigen::Vector2d> canvas = resample_polyline(raw, kCurveSpacingPx);
  const Camera camera = s.camera();
  std::vector<Eigen::Vector3d> world;
  for (const Eigen::Vector2d& q : canvas) world.push_back(camera.on_view_plane(q));
  const PartId id = add_curve(s.scene, world, pressure_at(o.stroke, canvas), camera, "curve");
  attach_by_overlap(s, id, m, r);
  s.selected = id;
  r.created.push_back(id);
  r.message = "curve of " + std::to_string(world.size()) + " points: orbit the view and redraw it";
}

// seed §5.1.2 steps 3-4.
void apply_operation(const op::Redraw& o, SessionState& s, OperationResult& r) {
  const PartId id = resolve_part(o.part, s);
  const CurvePayload& curve = curve_payload(s.scene, id);
  RedrawOptions options;
  options.matching = o.matching;
  const RedrawnCurve redrawn =
      redraw_curve(world_curve(s.scene, id), curve.drawn_in, s.camera(), canvas_points(o.stroke), options);
  set_curve(s.scene, id, redrawn.points, s.camera());
  r.created.push_back(id);
  r.removed.push_back(id);
  r.message = "redrawn: " + std::to_string(redrawn.matched_count) + " of " + std::to_string(redrawn.points.size()) +
              " points on their epipolar lines";
}

/// Gives a curve part the points `edit` makes of its world points, in the view it was drawn in.
template <class Edit>
void edit_curve(PartId part, SessionState& s, OperationResult& r, Edit edit) {
  const PartId id = resolve_part(part, s);
  const Camera drawn_in = curve_payload(s.scene, id).drawn_in;
  set_curve(s.scene, id, edit(world_curve(s.scene, id), drawn_in), drawn_in);
  r.created.push_back(id);
  r.removed.push_back(id);
}

std::size_t index_of(int point) {
  if (point < 0) throw InvalidInput("curve points are numbered from 1");
  return static_cast<std::size_t>(point);
}

// seed §5.1.2, simple editing.
void apply_operation(const op::MovePoint& o, SessionState& s, OperationResult& r) {
  edit_curve(o.part, s, r, [&](const std::vector<Eigen::Vector3d>& c, const Camera& drawn_in) {
    const std::size_t first = index_of(std::min(o.point, o.last < 0 ? o.point : o.last));
    const std::size_t last = index_of(std::max(o.point, o.last));
    return move_along_sight_lines(c, drawn_in, s.camera(), first, last, index_of(o.point), o.to);
  });
}

void apply_operation(const op::TranslateCurve& o, SessionState& s, OperationResult& r) {
  edit_curve(o.part, s, r, [&](const std::vector<Eigen::Vector3d>& c, const Camera& drawn_in) {
    return move_along_sight_lines(c, drawn_in, s.camera(), 0, c.size() - 1, index_of(o.point), o.to);
  });
}

void apply_operation(const op::Shear& o, SessionState& s, OperationResult& r) {
  edit_curve(o.part, s, r, [&](const std::vector<Eigen::Vector3d>& c, const Camera& drawn_in) {
    return shear_curve(c, drawn_in, s.camera(), index_of(o.point), o.to);
  });
}

// seed §5.1.3.
void apply_operation(const op::CrossSectionOp& o, SessionState& s, OperationResult& r) {
  const PartId id = resolve_part(o.part, s);
  CurvePayload curve = curve_payload(s.scene, id);
  const std::vector<Eigen::Vector3d> world = world_curve(s.scene, id);
  if (o.point < 0 || static_cast<std::size_t>(o.point) >= world.size())
    throw InvalidInput("the curve has no point " + std::to_string(o.point + 1) + " (it has " +
                       std::to_string(world.size()) + ")");
  const BishopFrame f = bishop_frames(world)[static_cast<std::size_t>(o.point)];
  const Eigen::Vector3d& centre = world[static_cast<std::size_t>(o.point)];
  const Camera camera = s.camera();
  std::vector<Eigen::Vector2d> outline;
  for (const Eigen::Vector2d& q : canvas_points(o.stroke)) {
    const Ray ray = camera.ray(q);
    if (std::abs(ray.direction.dot(f.tangent)) < 0.15)
      throw InvalidInput("the section's plane is seen edge-on from this view: turn the view to look along the curve");
    const Eigen::Vector3d x =
        ray.origin + ray.direction * ((centre - ray.origin).dot(f.tangent) / ray.direction.dot(f.tangent));
    outline.emplace_back((x - centre).dot(f.b1), (x - centre).dot(f.b2));
  }
  const double at = arc_length_fractions(world)[static_cast<std::size_t>(o.point)];
  std::erase_if(curve.sections, [&](const SectionKey& k) { return k.at == at; });
  curve.sections.push_back({at, star_section(outline, kSectionSamples)});
  s.scene.edit(id).shape = make_shape(s.scene.part(id).mesh(), std::move(curve));
  r.created.push_back(id);
  r.removed.push_back(id);
  r.message = std::to_string(curve_payload(s.scene, id).sections.size()) + " cross-sections: make the cylinder";
}

// seed §5.1.3 and §4.2.
void apply_operation(const op::Cylinder& o, SessionState& s, const BlobModelling& m, OperationResult& r) {
  const PartId id = resolve_part(o.part, s);
  const CurvePayload& curve = curve_payload(s.scene, id);
  if (!(o.radius > 0) || !(o.end_scale > 0)) throw InvalidInput("a cylinder's radius and end scale must be positive");
  const std::vector<Eigen::Vector3d> world = world_curve(s.scene, id);
  std::vector<CrossSection> sections;
  if (curve.sections.empty()) {
    for (double p : curve.pressure) sections.push_back(circle_section(o.radius * std::max(p, 0.15), kSectionSamples));
  } else {
    sections = sections_along(curve.sections, arc_length_fractions(world), {1.0, o.end_scale});
  }
  double mean = 0;
  for (const CrossSection& c : sections)
    for (double x : c.radius) mean += x / static_cast<double>(c.radius.size() * sections.size());
  const Mesh tube = generalized_cylinder(world, sections);
  const Blob blob = blob_from_mesh(tube, 2 * mean, m.blobs).blob;
  const Eigen::Isometry3d to_local = s.scene.world_transform(id).inverse();
  Part& part = s.scene.edit(id);
  part.shape = make_shape(blob.mesh.transformed(to_local), BlobPayload{blob.surface.transformed(to_local), blob.width});
  part.origin = "cylinder";
  r.created.push_back(id);
  r.removed.push_back(id);
  r.message = "cylinder: a blob of " + std::to_string(blob.surface.centre_count()) + " centres";
}

}  // namespace inkshape::core
