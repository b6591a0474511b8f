#include "stroke_projection.h"

#include <cmath>
#include <string>

#include "inkshape/core/geometry/polyline.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core::detail {

namespace {

const SilhouettePoint& nearest(const std::vector<SilhouettePoint>& sil, const View& view, const Eigen::Vector2d& q,
                               double snap_px, const char* which) {
  if (sil.empty()) throw InvalidOperation(std::string("the ") + which + " part has no silhouette in this view");
  const auto [best, best_d] = nearest_in_image(sil, view, q);
  if (best_d > snap_px)
    throw InvalidOperation(std::string("the stroke's ") + which + " is " + std::to_string(static_cast<int>(best_d)) +
                           " px from the silhouette (start and end it on the silhouette)");
  return *best;
}

}  // namespace

std::pair<const SilhouettePoint*, double> nearest_in_image(const std::vector<SilhouettePoint>& sil, const View& view,
                                                           const Eigen::Vector2d& q) {
  if (sil.empty()) throw InvalidOperation("the part has no silhouette in this view");
  const SilhouettePoint* best = nullptr;
  double best_d = 1e300;
  for (const SilhouettePoint& s : sil) {
    const double d = (view.world_to_canvas(s.position).head<2>() - q).norm();
    if (d < best_d) {
      best_d = d;
      best = &s;
    }
  }
  return {best, best_d};
}

ProjectedStroke project_between_silhouettes(const Stroke& stroke, const View& view,
                                            const std::vector<SilhouettePoint>& a,
                                            const std::vector<SilhouettePoint>& b, double snap_px, double resample_px) {
  if (stroke.points.size() < 2) throw InvalidInput("the stroke has fewer than 2 points");
  std::vector<Eigen::Vector2d> canvas;
  for (const StrokePoint& p : stroke.points) canvas.emplace_back(p.x, p.y);
  canvas = resample_polyline(canvas, resample_px / 3.0);
  if (canvas.size() < 2) throw InvalidInput("the stroke is a single point");
  const SilhouettePoint& sa = nearest(a, view, canvas.front(), snap_px, "start");
  const SilhouettePoint& sb = nearest(b, view, canvas.back(), snap_px, "end");
  ProjectedStroke out;
  out.start = sa.position;
  out.end = sb.position;
  out.start_normal = sa.normal;
  out.end_normal = sb.normal;
  const Eigen::Vector3d eye = view.toward_eye();
  const Eigen::Vector3d mean_normal = (sa.normal + sb.normal).normalized();
  Eigen::Vector3d plane_normal = (out.end - out.start).cross(mean_normal);
  if (!(plane_normal.norm() > 1e-9) || std::abs(plane_normal.normalized().dot(eye)) < 0.2) plane_normal = eye;
  plane_normal.normalize();
  const Eigen::Vector3d origin = 0.5 * (out.start + out.end);
  // Snap the ends: the stroke runs from S to E exactly (seed §4.3.4: "snapped to these points").
  canvas.front() = view.world_to_canvas(out.start).head<2>();
  canvas.back() = view.world_to_canvas(out.end).head<2>();
  for (const Eigen::Vector2d& q : canvas) {
    const Eigen::Vector3d p = view.canvas_to_world(q.x(), q.y());
    const double t = (origin - p).dot(plane_normal) / eye.dot(plane_normal);
    out.points.push_back(p + t * eye);
  }
  const std::size_t n = out.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d tangent = (out.points[std::min(i + 1, n - 1)] - out.points[i > 0 ? i - 1 : 0]).normalized();
    out.normals.push_back(plane_normal.cross(tangent).normalized());
  }
  return out;
}

}  // namespace inkshape::core::detail
