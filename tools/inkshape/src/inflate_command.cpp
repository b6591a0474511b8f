#include "inflate_command.h"

#include <cstdio>

#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/contour/self_intersections.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/scene/contour_parts.h"
#include "inkshape/core/sketch/counted.h"

namespace inkshape::cli {
namespace {

json completion_summary(const core::ContourSurface& s) {
  json configs = json::array();
  for (const auto& c : s.completion.configurations) {
    std::size_t hidden_cusps = 0;
    for (const auto& h : c.hidden) hidden_cusps += h.hidden_cusp.has_value();
    configs.push_back({{"energy", c.energy}, {"hidden_contours", c.hidden.size()}, {"hidden_cusps", hidden_cusps}});
  }
  return {{"tees", s.completion.junctions.tees()},
          {"cusps", s.completion.junctions.cusps()},
          {"cleanup", core::describe(s.completion.cleanup)},
          {"configurations", configs},
          {"alternative", s.alternative + 1}};
}

json contour_report(const core::ContourSurface& s, const std::string& path, const ContourFlags& flags,
                    std::size_t self_intersections) {
  const core::MeshTopology t = core::mesh_topology(s.mesh);
  const core::ContourStageTimes& ms = s.times;
  return {{"input", path},
          {"mode", "contour"},
          {"inflation", flags.inflation},
          {"rings", flags.flat_rings ? "flat" : "tilted"},
          {"completion", completion_summary(s)},
          {"surface",
           {{"vertices", s.mesh.positions.size()},
            {"faces", s.mesh.triangles.size()},
            {"closed", t.closed},
            {"manifold", t.manifold},
            {"oriented", t.oriented},
            {"components", t.components},
            {"genus", t.genus},
            {"self_intersections", self_intersections},
            {"stack_order_violations", s.order_violations},
            {"remeshed", s.remeshed},
            {"panels", s.panels},
            {"clusters", s.clusters}}},
          {"contour_stages",
           {{"completion_ms", ms.completion},
            {"triangulation_ms", ms.triangulation},
            {"panels_ms", ms.panels},
            {"paneling_ms", ms.paneling},
            {"embedding_ms", ms.embedding},
            {"inflation_ms", ms.inflation},
            {"mesh_ms", ms.mesh},
            {"remeshing_ms", ms.remeshing}}}};
}

// SmoothSketch on a file (seed ch. 3): one contour-surface part.
int inflate_contour(const std::string& path, const core::Sketch& sketch, const ContourFlags& flags, const Outputs& out) {
  core::ContourSurfaceOptions o;
  o.alternative = flags.alternative - 1;
  o.inflation = flags.inflation == "mass-spring" ? core::ContourInflation::mass_spring : core::ContourInflation::energy;
  o.remesh = flags.remesh;
  o.energy.tilt_rings = !flags.flat_rings;
  const auto t0 = std::chrono::steady_clock::now();
  core::ContourSurface surface;
  try {
    surface = core::build_contour_surface(sketch, o);
  } catch (const std::exception& e) {
    return fail(path + ": " + e.what());
  }
  const double ms = elapsed_ms(t0);
  // CGAL's check, independent of the core's own (docs/contour_surfaces.md §5): a surface that
  // passes through itself is an error, and nothing is written.
  const std::size_t crossings = core::count_self_intersections(surface.mesh);
  if (crossings > 0)
    return fail(path + ": the surface intersects itself (" + std::to_string(crossings) +
                " pairs of triangles, CGAL); nothing was written");
  const std::string cleanup = core::describe(surface.completion.cleanup);
  const std::string junctions = core::counted(surface.completion.junctions.tees(), "tee") + ", " +
                                core::counted(surface.completion.junctions.cusps(), "cusp");
  std::fprintf(stderr, "%s: %s%s; alternative %d of %zu; %s; %s (%.1f ms)\n", path.c_str(),
               cleanup.empty() ? "" : (cleanup + "; ").c_str(), junctions.c_str(), flags.alternative,
               surface.completion.configurations.size(), core::counted(surface.panels, "panel").c_str(),
               core::counted(surface.mesh.triangles.size(), "triangle").c_str(), ms);
  core::Scene scene;
  core::add_contour_surface(scene, surface, sketch.strokes, "contour");
  return finish(scene, out, contour_report(surface, path, flags, crossings), ms);
}

int inflate_blobs(const std::string& path, const core::Sketch& sketch, bool pressure_depth, const Outputs& out) {
  const auto r = replay(sketch.canvas, pressure_depth, stroke_operations(sketch.strokes));
  if (!r) return 1;
  return finish(r->session.scene(), out, {{"input", path}, {"mode", "blobs"}, {"operations", r->log}}, r->model_ms);
}

}  // namespace

int inflate_command(const std::string& path, const std::string& mode, const ContourFlags& contour,
                    bool pressure_depth, const Outputs& out) {
  auto loaded = load_document(path, core::parse_sketch_json);
  if (!loaded) return fail(loaded.error().message);
  const core::Sketch& sketch = *loaded;
  const std::string m = mode.empty() ? std::string(core::mode_name(sketch.mode)) : mode;
  if (sketch.strokes.empty()) return fail(path + ": the sketch has no strokes");
  if (core::parse_mode(m) == core::Mode::contour) return inflate_contour(path, sketch, contour, out);
  if (contour.given) return fail("--alternative, --inflation, --remesh and --flat-rings apply to --mode contour only");
  if (core::parse_mode(m) != core::Mode::blobs)
    return fail("mode \"" + m + "\" is not available yet (curves mode is its own issue); use --mode blobs or contour");
  return inflate_blobs(path, sketch, pressure_depth, out);
}

}  // namespace inkshape::cli
