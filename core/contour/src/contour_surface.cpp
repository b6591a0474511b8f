#include "inkshape/core/contour/contour_surface.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/panels.h"
#include "inkshape/core/contour/sheet_crossings.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/contour/stack_order.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

class StageClock {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// The world mesh (docs/coordinates.md) of the inflated paneling, with area-weighted normals.
Mesh world_mesh(const PlanarTriangulation& t, const Paneling& p, const std::vector<double>& z, const Canvas& canvas) {
  const double w = canvas.width, h = canvas.height, s = 6.0 / w;
  Mesh m;
  for (std::size_t v = 0; v < p.vertex_count(); ++v) {
    const Eigen::Vector2d& q = t.points[static_cast<std::size_t>(p.point[v])];
    m.positions.emplace_back((q.x() - w / 2) * s, (q.y() + h / 2) * s, z[v] * s);
  }
  for (const auto& tri : p.triangles)
    m.triangles.push_back(
        {static_cast<std::uint32_t>(tri[0]), static_cast<std::uint32_t>(tri[1]), static_cast<std::uint32_t>(tri[2])});
  compute_vertex_normals(m);
  return m;
}

/// A surface that failed is an error, never a result (docs/contour_surfaces.md §5, "No silent
/// garbage"): depths that are not finite or run away, sheets out of order, sheets that cross, a
/// glued complex that is not a closed oriented manifold.
void check_inflated(const std::vector<double>& z, const ContourSurface& s, double diagonal_px) {
  double deepest = 0;
  for (double v : z) {
    if (!std::isfinite(v)) throw NumericalFailure("the inflation left a depth that is not a finite number");
    deepest = std::max(deepest, std::abs(v));
  }
  if (deepest > 20 * diagonal_px)
    throw NumericalFailure("the inflation ran away: a depth of " + std::to_string(std::lround(deepest)) +
                           " px under a drawing " + std::to_string(std::lround(diagonal_px)) + " px across");
  if (s.order_violations > 0)
    throw NumericalFailure("after inflation " + std::to_string(s.order_violations) +
                           " pairs of sheets are out of order: the surface would pass through itself");
  if (const std::size_t n = count_sheet_crossings(s.mesh); n > 0)
    throw NumericalFailure("after inflation the sheets cross " + std::to_string(n) + " times");
  const MeshTopology top = mesh_topology(s.mesh);
  if (!top.closed || !top.manifold || !top.oriented || top.degenerate_triangles > 0)
    throw NumericalFailure(std::string("the glued sheets are not a closed surface (") +
                           (!top.closed ? "open" : !top.manifold ? "not manifold" : !top.oriented ? "not oriented" : "degenerate triangles") + ")");
}

double diagonal(const PlanarTriangulation& t) {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Eigen::Vector2d& p : t.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return t.points.empty() ? 0.0 : (hi - lo).norm();
}

/// The stages after completion (see surface_from_labeled_drawing).
ContourSurface surface_stages(const LabeledDrawing& drawing, const Canvas& canvas, const ContourSurfaceOptions& o) {
  ContourSurface out;
  StageClock clock;
  const PlanarTriangulation t = triangulate_drawing(drawing, o.triangulation);
  out.times.triangulation = clock.lap();
  const Panels panels = find_panels(drawing, t);
  out.times.panels = clock.lap();
  const Paneling p = build_paneling(drawing, t, panels);
  out.times.paneling = clock.lap();
  const std::vector<double> embedding = embed_paneling(drawing, t, p, o.embedding);
  out.times.embedding = clock.lap();
  const std::vector<double> z = o.inflation == ContourInflation::energy
                                    ? inflate_energy(t, p, embedding, o.energy)
                                    : inflate_mass_spring(t, p, embedding, o.mass_spring);
  out.times.inflation = clock.lap();
  out.order_violations = stack_order_violations(p, z);
  out.mesh = world_mesh(t, p, z, canvas);
  check_inflated(z, out, diagonal(t));
  out.times.mesh = clock.lap();
  if (o.remesh) {
    SurfaceRemeshing r = remesh_surface(out.mesh, p.folds, o.remeshing);
    out.remeshed = r.remeshed;
    out.mesh = std::move(r.mesh);
    out.times.remeshing = clock.lap();
  }
  out.panels = panels.panels.size();
  for (const auto& c : p.vertex_clusters) out.clusters += c.size();
  out.surface_vertices = p.vertex_count();
  return out;
}

}  // namespace

ContourSurface surface_from_labeled_drawing(const LabeledDrawing& drawing, const Canvas& canvas,
                                            const ContourSurfaceOptions& o) {
  try {
    return surface_stages(drawing, canvas, o);
  } catch (const std::out_of_range& e) {
    // A lookup past the end: the drawing's vertices, edges and labels do not fit together.
    throw InvalidInput(std::string("the labeled drawing is inconsistent (") + e.what() + ")");
  }
}

// seed §3.4-3.7.
ContourSurface build_contour_surface(const Sketch& sketch, const ContourSurfaceOptions& o) {
  StageClock clock;
  FiguralCompletion completion = complete_figure(sketch, o.completion);
  const double completion_ms = clock.lap();
  if (completion.configurations.empty())
    throw UncompletableDrawing(UncompletableDrawing::Reason::no_valid_pairing,
                               "build_contour_surface: no configuration");
  if (o.alternative < 0 || static_cast<std::size_t>(o.alternative) >= completion.configurations.size())
    throw InvalidInput("build_contour_surface: alternative " + std::to_string(o.alternative + 1) + " of " +
                       std::to_string(completion.configurations.size()) + " does not exist");
  apply_control_point_moves(completion, o.alternative, o.moves, o.completion.hidden);
  ContourSurface out = surface_from_labeled_drawing(
      completion.configurations[static_cast<std::size_t>(o.alternative)].drawing, sketch.canvas, o);
  out.times.completion = completion_ms;
  out.alternative = o.alternative;
  out.completion = std::move(completion);
  return out;
}

}  // namespace inkshape::core
