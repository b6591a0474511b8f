// inkshape: the modelling commands of the core on files (sketches and sessions in, meshes out).
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/contour/self_intersections.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/io/scene_export.h"
#include "inkshape/core/io/session_json.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/scene/contour_parts.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"
#include "inkshape/util/text_file.h"

namespace {

using nlohmann::json;
namespace core = inkshape::core;

int fail(const std::string& message) {
  std::fprintf(stderr, "inkshape: %s\n", message.c_str());
  return 1;
}

// Reads and parses a document; the error names the file and says why.
template <class Parse>
auto load_document(const std::string& path, Parse parse) -> inkshape::Expected<decltype(parse(std::string_view{}))> {
  auto text = inkshape::util::read_text_file(path);
  if (!text) return text.error();
  try {
    return parse(*text);
  } catch (const core::InvalidInput& e) {
    return inkshape::make_error(path + ": " + e.what());
  }
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

json part_report(const core::Scene& scene, core::PartId id) {
  const core::Part& p = scene.part(id);
  const core::MeshTopology t = core::mesh_topology(p.mesh());
  json parent = p.parent == core::kNoPart ? json(nullptr) : json(p.parent);
  json r = {{"id", id},
            {"name", p.name},
            {"origin", p.origin},
            {"parent", parent},
            {"children", p.children},
            {"vertices", p.mesh().positions.size()},
            {"faces", p.mesh().triangles.size()},
            {"closed", t.closed},
            {"manifold", t.manifold},
            {"oriented", t.oriented},
            {"components", t.components},
            {"genus", t.genus}};
  if (const core::BlobPayload* blob = p.blob()) r["centres"] = blob->surface.centre_count();
  return r;
}

struct Outputs {
  std::vector<std::string> meshes;
  std::string report;
};

// Exports the scene to every requested file and writes the report; all writes are atomic.
int finish(const core::Scene& scene, const Outputs& out, json report, double model_ms) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const std::string& path : out.meshes) {
    std::string bytes;
    try {
      bytes = core::export_scene(scene, core::mesh_format_for(path));
    } catch (const std::exception& e) {
      return fail(path + ": " + e.what());
    }
    if (auto s = inkshape::util::write_file_atomic(path, bytes); !s) return fail(s.error().message);
    std::fprintf(stderr, "wrote %s (%zu parts, %zu bytes)\n", path.c_str(), scene.size(), bytes.size());
  }
  json parts = json::array();
  for (core::PartId id : scene.ids()) parts.push_back(part_report(scene, id));
  report["parts"] = parts;
  report["stages"] = {{"model_ms", model_ms}, {"export_ms", elapsed_ms(t0)}};
  if (!out.report.empty()) {
    if (auto s = inkshape::util::write_file_atomic(out.report, report.dump(2) + "\n"); !s)
      return fail(s.error().message);
  }
  return 0;
}

// Applies operations with progress on stderr; the first failure stops with its reason.
bool apply_all(core::Session& session, const std::vector<std::pair<std::string, core::Operation>>& ops, json& log) {
  std::size_t i = 0;
  for (const auto& [where, op] : ops) {
    ++i;
    try {
      const core::OperationResult r = session.apply(op);
      json entry = {{"op", r.operation}, {"ms", r.milliseconds}, {"created", r.created}, {"removed", r.removed}};
      for (const auto& [stage, ms] : r.stages) entry[stage] = ms;
      std::string line = "[" + std::to_string(i) + "/" + std::to_string(ops.size()) + "] " + r.operation;
      if (std::holds_alternative<core::op::StrokeOp>(op) && !r.created.empty()) {
        const core::PartId parent = r.parent.parent;
        entry["parent"] = parent == core::kNoPart ? json(nullptr) : json(parent);
        entry["overlap"] = r.parent.ratio;
        entry["by_proximity"] = r.parent.by_proximity;
        line += " -> part " + std::to_string(r.created[0]) +
                (parent == core::kNoPart ? std::string(", no parent") : ", parent " + std::to_string(parent));
      }
      char ms[32];
      std::snprintf(ms, sizeof ms, " (%.1f ms)", r.milliseconds);
      std::fprintf(stderr, "%s%s\n", line.c_str(), ms);
      log.push_back(entry);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "inkshape: %s (%s): %s\n", where.c_str(), core::operation_name(op).c_str(), e.what());
      return false;
    }
  }
  return true;
}

// Options of `inflate` that only contour mode reads.
struct ContourFlags {
  int alternative = 1;  // 1-based, as `complete` numbers them
  std::string inflation = "energy";
  bool remesh = false;
  bool given = false;
};

json contour_report(const core::ContourSurface& s, const std::string& path, const ContourFlags& flags,
                    std::size_t self_intersections) {
  const core::MeshTopology t = core::mesh_topology(s.mesh);
  json configs = json::array();
  for (const auto& c : s.completion.configurations) {
    std::size_t hidden_cusps = 0;
    for (const auto& h : c.hidden) hidden_cusps += h.hidden_cusp.has_value();
    configs.push_back({{"energy", c.energy}, {"hidden_contours", c.hidden.size()}, {"hidden_cusps", hidden_cusps}});
  }
  const core::ContourStageTimes& ms = s.times;
  return {{"input", path},
          {"mode", "contour"},
          {"inflation", flags.inflation},
          {"completion",
           {{"tees", s.completion.junctions.tees()},
            {"cusps", s.completion.junctions.cusps()},
            {"cleanup", core::describe(s.completion.cleanup)},
            {"configurations", configs},
            {"alternative", s.alternative + 1}}},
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
int cmd_inflate_contour(const std::string& path, const core::Sketch& sketch, const ContourFlags& flags,
                        const Outputs& out) {
  core::ContourSurfaceOptions o;
  o.alternative = flags.alternative - 1;
  o.inflation = flags.inflation == "mass-spring" ? core::ContourInflation::mass_spring : core::ContourInflation::energy;
  o.remesh = flags.remesh;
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
  std::fprintf(stderr, "%s: %s%zu tees, %zu cusps; alternative %d of %zu; %zu panels; %zu triangles (%.1f ms)\n",
               path.c_str(), cleanup.empty() ? "" : (cleanup + "; ").c_str(), surface.completion.junctions.tees(),
               surface.completion.junctions.cusps(), flags.alternative, surface.completion.configurations.size(),
               surface.panels, surface.mesh.triangles.size(), ms);
  core::Scene scene;
  core::add_contour_surface(scene, surface, sketch.strokes, "contour");
  return finish(scene, out, contour_report(surface, path, flags, crossings), ms);
}

int cmd_inflate(const std::string& path, const std::string& mode, const ContourFlags& contour, bool pressure_depth,
                const Outputs& out) {
  auto loaded = load_document(path, core::parse_sketch_json);
  if (!loaded) return fail(loaded.error().message);
  const core::Sketch& sketch = *loaded;
  const std::string m = mode.empty() ? std::string(core::mode_name(sketch.mode)) : mode;
  if (sketch.strokes.empty()) return fail(path + ": the sketch has no strokes");
  if (core::parse_mode(m) == core::Mode::contour) return cmd_inflate_contour(path, sketch, contour, out);
  if (contour.given) return fail("--alternative, --inflation and --remesh apply to --mode contour only");
  if (core::parse_mode(m) != core::Mode::blobs)
    return fail("mode \"" + m + "\" is not available yet (curves mode is its own issue); use --mode blobs or contour");
  core::SessionOptions options;
  options.canvas = sketch.canvas;
  options.blobs.inflation.pressure_depth = pressure_depth;
  core::Session session(options);
  std::vector<std::pair<std::string, core::Operation>> ops;
  for (std::size_t i = 0; i < sketch.strokes.size(); ++i)
    ops.emplace_back("strokes[" + std::to_string(i) + "]", core::op::StrokeOp{sketch.strokes[i]});
  json log = json::array();
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = apply_all(session, ops, log);
  const double ms = elapsed_ms(t0);
  if (!ok) return 1;
  return finish(session.scene(), out, {{"input", path}, {"mode", "blobs"}, {"operations", log}}, ms);
}

int cmd_run(const std::string& path, const Outputs& out, const std::string& save, bool pressure_depth) {
  auto loaded = load_document(path, core::parse_session_json);
  if (!loaded) return fail(loaded.error().message);
  const core::SessionDocument& doc = *loaded;
  core::SessionOptions options;
  options.canvas = doc.sketch.canvas;
  options.blobs.inflation.pressure_depth = pressure_depth;
  core::Session session(options);
  std::vector<std::pair<std::string, core::Operation>> ops;
  for (std::size_t i = 0; i < doc.sketch.strokes.size(); ++i)
    ops.emplace_back("strokes[" + std::to_string(i) + "]", core::op::StrokeOp{doc.sketch.strokes[i]});
  for (std::size_t i = 0; i < doc.operations.size(); ++i)
    ops.emplace_back("operations[" + std::to_string(i) + "]", doc.operations[i]);
  json log = json::array();
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = apply_all(session, ops, log);
  const double ms = elapsed_ms(t0);
  if (!ok) return 1;
  if (!save.empty()) {
    if (auto s = inkshape::util::write_file_atomic(
            save, core::to_session_json(session.options().canvas, session.log()) + "\n");
        !s)
      return fail(s.error().message);
  }
  if (session.scene().size() == 0) return fail(path + ": the session leaves an empty scene: nothing to write");
  return finish(session.scene(), out, {{"input", path}, {"mode", "blobs"}, {"operations", log}}, ms);
}

json point_json(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

json completion_json(const core::FiguralCompletion& f, const std::string& input, double ms) {
  const core::ContourJunctions& j = f.junctions;
  json tees = json::array(), cusps = json::array();
  for (std::size_t e = 0; e < j.endpoints.size(); ++e) {
    const auto& p = j.endpoints[e];
    json o = {{"endpoint", e},
              {"position", point_json(p.position)},
              {"direction", point_json(p.direction)},
              {"strokes", j.chains[static_cast<std::size_t>(p.chain)].strokes},
              {"at_start", p.at_start}};
    if (p.kind == core::EndpointKind::tee) {
      o["on_strokes"] = j.chains[static_cast<std::size_t>(p.touched_chain)].strokes;
      tees.push_back(o);
    } else {
      cusps.push_back(o);
    }
  }
  json configs = json::array();
  for (const auto& c : f.configurations) {
    json hidden = json::array(), hidden_cusps = json::array(), edges = json::array();
    for (const auto& h : c.hidden) {
      json pieces = json::array();
      for (std::size_t k = 0; k < h.pieces.size(); ++k) {
        json ctrl = json::array();
        for (const auto& p : h.pieces[k].p) ctrl.push_back(point_json(p));
        pieces.push_back({{"bezier", ctrl}, {"label", h.labels[k]}});
      }
      json o = {{"from", h.from}, {"to", h.to}, {"energy", h.energy}, {"pieces", pieces}};
      if (h.hidden_cusp) {
        o["hidden_cusp"] = {{"position", point_json(h.hidden_cusp->position)},
                            {"direction", point_json(h.hidden_cusp->direction)}};
        hidden_cusps.push_back(o["hidden_cusp"]);
      }
      hidden.push_back(o);
    }
    for (const auto& e : c.drawing.edges) {
      json pts = json::array();
      for (const auto& p : e.points) pts.push_back(point_json(p));
      edges.push_back({{"from", e.from},
                       {"to", e.to},
                       {"label", e.label},
                       {"hidden", e.hidden},
                       {"next", e.next},
                       {"points", pts}});
    }
    configs.push_back(
        {{"energy", c.energy}, {"hidden_contours", hidden}, {"hidden_cusps", hidden_cusps}, {"edges", edges}});
  }
  json rejected = json::object();
  for (std::size_t r = 1; r < f.rejected.size(); ++r)
    rejected[core::pair_rule_name(static_cast<core::PairRule>(r))] = f.rejected[r];
  return {{"input", input},
          {"tees", tees},
          {"cusps", cusps},
          {"candidate_pairs", f.candidate_pairs},
          {"rejected_pairs", rejected},
          {"configurations_searched", f.searched},
          {"beam_width", f.beam_width},
          {"ms", ms},
          {"configurations", configs}};
}

// Figure 3.18: visible contours black, hidden label 1 blue, label 2 red; one panel per configuration.
std::string completion_svg(const core::FiguralCompletion& f, const core::Canvas& canvas) {
  const std::size_t n = std::max<std::size_t>(1, f.configurations.size());
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvas.width * n << "\" height=\"" << canvas.height + 30
    << "\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t i = 0; i < f.configurations.size(); ++i) {
    const auto& c = f.configurations[i];
    s << "<g transform=\"translate(" << canvas.width * i << ",0)\">\n";
    s << "<rect x=\"0.5\" y=\"0.5\" width=\"" << canvas.width - 1 << "\" height=\"" << canvas.height - 1
      << "\" fill=\"none\" stroke=\"#ccc\"/>\n";
    for (const auto& e : c.drawing.edges) {
      const char* colour = !e.hidden ? "black" : e.label == 1 ? "blue" : e.label == 2 ? "red" : "purple";
      s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\""
        << (e.hidden ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
      for (const auto& p : e.points) s << p.x() << ',' << p.y() << ' ';
      s << "\"><title>label " << e.label << "</title></polyline>\n";
    }
    for (const auto& v : c.drawing.vertices) {
      const char* colour = v.kind == core::VertexKind::tee            ? "green"
                           : v.kind == core::VertexKind::visible_cusp ? "orange"
                           : v.kind == core::VertexKind::hidden_cusp  ? "magenta"
                                                                      : "none";
      s << "<circle cx=\"" << v.position.x() << "\" cy=\"" << v.position.y() << "\" r=\"4\" fill=\"" << colour
        << "\"/>\n";
    }
    char label[96];
    std::snprintf(label, sizeof label, "%s %zu: energy %.3g", i == 0 ? "best" : "alternative", i + 1, c.energy);
    s << "<text x=\"8\" y=\"" << canvas.height + 20 << "\" font-family=\"sans-serif\" font-size=\"14\">" << label
      << "</text>\n</g>\n";
  }
  s << "</svg>\n";
  return s.str();
}

int cmd_complete(const std::string& path, bool as_json, const std::string& svg, int alternatives, int beam) {
  auto loaded = load_document(path, core::parse_sketch_json);
  if (!loaded) return fail(loaded.error().message);
  const core::Sketch& sketch = *loaded;
  core::FiguralCompletionOptions o;
  o.alternatives = alternatives;
  o.search.beam_width = beam;
  const auto t0 = std::chrono::steady_clock::now();
  core::FiguralCompletion f;
  try {
    f = core::complete_figure(sketch, o);
  } catch (const core::UncompletableDrawing& e) {
    if (as_json)
      std::printf("%s\n",
                  json{{"input", path},
                       {"error", {{"reason", std::string(core::reason_name(e.reason()))}, {"message", e.what()}}}}
                      .dump(2)
                      .c_str());
    return fail(path + ": " + e.what());
  } catch (const core::InvalidInput& e) {
    return fail(path + ": " + e.what());
  }
  const double ms = elapsed_ms(t0);
  if (as_json) {
    std::printf("%s\n", completion_json(f, path, ms).dump(2).c_str());
  } else {
    std::printf("%s: %zu tees, %zu cusps; %zu candidate pairs; %zu configurations (%.1f ms)\n", path.c_str(),
                f.junctions.tees(), f.junctions.cusps(), f.candidate_pairs, f.configurations.size(), ms);
    for (std::size_t i = 0; i < f.configurations.size(); ++i) {
      const auto& c = f.configurations[i];
      std::size_t hc = 0;
      for (const auto& h : c.hidden) hc += h.hidden_cusp.has_value();
      std::printf("  %zu. energy %.4g: %zu hidden contours, %zu hidden cusps\n", i + 1, c.energy, c.hidden.size(), hc);
    }
  }
  if (!svg.empty()) {
    if (auto s = inkshape::util::write_file_atomic(svg, completion_svg(f, sketch.canvas)); !s)
      return fail(s.error().message);
    std::fprintf(stderr, "wrote %s\n", svg.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inkshape: sketch-based modelling on files (sketch/1 and session/1 documents in, meshes out)"};
  app.require_subcommand(1);

  std::string sketch_path, mode;
  Outputs inflate_out;
  auto* inflate = app.add_subcommand(
      "inflate",
      "blobs: inflate every closed stroke into a blob, with automatic hierarchy (seed ch. 4); contour: complete the "
      "drawing's hidden contours and build its smooth closed surface (seed ch. 3)");
  inflate->add_option("SKETCH", sketch_path, "sketch/1 JSON document")->required()->check(CLI::ExistingFile);
  inflate->add_option("--mode", mode, "modelling mode: blobs or contour (default: the sketch's own mode)")
      ->check(CLI::IsMember({"blobs", "contour", "curves"}));
  ContourFlags contour;
  auto* alternative =
      inflate->add_option("--alternative", contour.alternative, "contour mode: the completion to build, 1 the best")
          ->check(CLI::Range(1, 16));
  auto* inflation = inflate
                        ->add_option("--inflation", contour.inflation,
                                     "contour mode: energy (Poisson heights, the default) or mass-spring (seed §3.7.1)")
                        ->check(CLI::IsMember({"energy", "mass-spring"}));
  auto* remesh =
      inflate->add_flag("--remesh", contour.remesh,
                        "contour mode: remesh the surface isotropically, contours kept (seed §3.7.1; slower, "
                        "even triangles)");
  bool pressure_depth = false;
  const std::string pressure_help =
      "blobs: the stroke's mean pressure sets the blob's depth, 0.4 to 1.6 of the seed's (docs/implicit_surfaces.md "
      "§6)";
  inflate->add_flag("--pressure-depth", pressure_depth, pressure_help);
  inflate->add_option("-o,--output", inflate_out.meshes, "mesh file(s) to write: .obj, .ply, .stl or .glb")->required();
  inflate->add_option("--report", inflate_out.report,
                      "JSON report: per part vertex/face counts, closed, manifold, genus, parent; timings; in contour "
                      "mode also the completion, every stage's time and the self-intersection count");

  std::string session_path, save;
  Outputs run_out;
  auto* run = app.add_subcommand("run", "replay a session/1 document (strokes and operations) and write the model");
  run->add_option("SESSION", session_path, "session/1 (or sketch/1) JSON document")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("-o,--output", run_out.meshes, "mesh file(s) to write: .obj, .ply, .stl or .glb")->required();
  run->add_option("--report", run_out.report, "JSON report (as for inflate)");
  run->add_option("--save", save, "write the session as replayed (session/1) to this file");
  run->add_flag("--pressure-depth", pressure_depth, pressure_help);

  std::string complete_path, svg;
  bool as_json = false;
  int alternatives = 3, beam = 3;
  auto* complete = app.add_subcommand(
      "complete", "figural completion of a contour drawing (seed §3.4): tees, cusps, hidden contours, Huffman labels");
  complete->add_option("SKETCH", complete_path, "sketch/1 JSON document of visible contours")
      ->required()
      ->check(CLI::ExistingFile);
  complete->add_flag(
      "--json", as_json,
      "print tees, cusps, hidden contours (Bezier control points and labels), labeled edges and energies as JSON");
  complete->add_option("--svg", svg,
                       "draw the configurations (visible black, hidden label 1 blue, label 2 red), one panel each");
  complete->add_option("--alternatives", alternatives, "configurations to return, best first")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  complete->add_option("--beam", beam, "beam width of the search")->capture_default_str()->check(CLI::Range(1, 64));

  CLI11_PARSE(app, argc, argv);
  // Check the output formats before doing any work.
  for (const auto* outs : {&inflate_out.meshes, &run_out.meshes})
    for (const std::string& p : *outs) {
      try {
        (void)core::mesh_format_for(p);
      } catch (const std::exception& e) {
        return fail(e.what());
      }
    }
  contour.given = alternative->count() + inflation->count() + remesh->count() > 0;
  if (*inflate) return cmd_inflate(sketch_path, mode, contour, pressure_depth, inflate_out);
  if (*run) return cmd_run(session_path, run_out, save, pressure_depth);
  if (*complete) return cmd_complete(complete_path, as_json, svg, alternatives, beam);
  return 0;
}
