// inkshape: the modelling commands of the core on files (sketches and sessions in, meshes out).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "inkshape/core/errors.h"
#include "inkshape/core/scene_export.h"
#include "inkshape/core/session.h"
#include "inkshape/core/session_json.h"
#include "inkshape/host/atomic_file.h"

namespace {

using nlohmann::json;
namespace core = inkshape::core;

int fail(const std::string& message) {
  std::fprintf(stderr, "inkshape: %s\n", message.c_str());
  return 1;
}

// Reads a whole file, or says why not.
bool read_file(const std::string& path, std::string& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

json part_report(const core::Scene& scene, core::PartId id) {
  const core::Part& p = scene.part(id);
  const core::MeshTopology t = core::mesh_topology(p.mesh);
  json parent = p.parent == core::kNoPart ? json(nullptr) : json(p.parent);
  return {{"id", id},           {"name", p.name},         {"origin", p.origin},       {"parent", parent},
          {"children", p.children}, {"vertices", p.mesh.positions.size()}, {"faces", p.mesh.triangles.size()},
          {"closed", t.closed}, {"manifold", t.manifold}, {"oriented", t.oriented}, {"components", t.components},
          {"genus", t.genus},   {"centres", p.surface.centre_count()}};
}

struct Outputs {
  std::vector<std::string> meshes;
  std::string report;
};

// Exports the scene to every requested file and writes the report; all writes are atomic.
int finish(const core::Session& session, const Outputs& out, json report, double model_ms) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const std::string& path : out.meshes) {
    std::string bytes;
    try {
      bytes = core::export_scene(session.scene(), core::mesh_format_for(path));
    } catch (const std::exception& e) {
      return fail(path + ": " + e.what());
    }
    if (auto s = inkshape::host::write_file_atomic(path, bytes); !s) return fail(s.error().message);
    std::fprintf(stderr, "wrote %s (%zu parts, %zu bytes)\n", path.c_str(), session.scene().size(), bytes.size());
  }
  json parts = json::array();
  for (core::PartId id : session.scene().ids()) parts.push_back(part_report(session.scene(), id));
  report["parts"] = parts;
  report["stages"] = {{"model_ms", model_ms}, {"export_ms", elapsed_ms(t0)}};
  if (!out.report.empty()) {
    if (auto s = inkshape::host::write_file_atomic(out.report, report.dump(2) + "\n"); !s) return fail(s.error().message);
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

int cmd_inflate(const std::string& path, const std::string& mode, const Outputs& out) {
  std::string text, error;
  if (!read_file(path, text, error)) return fail(error);
  core::Sketch sketch;
  try {
    sketch = core::parse_sketch_json(text);
  } catch (const core::InvalidInput& e) {
    return fail(path + ": " + e.what());
  }
  const std::string m = mode.empty() ? sketch.mode : mode;
  if (m != "blobs")
    return fail("mode \"" + m + "\" is not available yet (contour and curves modes are their own issues); use --mode blobs");
  if (sketch.strokes.empty()) return fail(path + ": the sketch has no strokes");
  core::SessionOptions options;
  options.canvas = sketch.canvas;
  core::Session session(options);
  std::vector<std::pair<std::string, core::Operation>> ops;
  for (std::size_t i = 0; i < sketch.strokes.size(); ++i) ops.emplace_back("strokes[" + std::to_string(i) + "]", core::op::StrokeOp{sketch.strokes[i]});
  json log = json::array();
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = apply_all(session, ops, log);
  const double ms = elapsed_ms(t0);
  if (!ok) return 1;
  return finish(session, out, {{"input", path}, {"mode", "blobs"}, {"operations", log}}, ms);
}

int cmd_run(const std::string& path, const Outputs& out, const std::string& save) {
  std::string text, error;
  if (!read_file(path, text, error)) return fail(error);
  core::SessionDocument doc;
  try {
    doc = core::parse_session_json(text);
  } catch (const core::InvalidInput& e) {
    return fail(path + ": " + e.what());
  }
  core::SessionOptions options;
  options.canvas = doc.sketch.canvas;
  core::Session session(options);
  std::vector<std::pair<std::string, core::Operation>> ops;
  for (std::size_t i = 0; i < doc.sketch.strokes.size(); ++i) ops.emplace_back("strokes[" + std::to_string(i) + "]", core::op::StrokeOp{doc.sketch.strokes[i]});
  for (std::size_t i = 0; i < doc.operations.size(); ++i) ops.emplace_back("operations[" + std::to_string(i) + "]", doc.operations[i]);
  json log = json::array();
  const auto t0 = std::chrono::steady_clock::now();
  const bool ok = apply_all(session, ops, log);
  const double ms = elapsed_ms(t0);
  if (!ok) return 1;
  if (!save.empty()) {
    if (auto s = inkshape::host::write_file_atomic(save, core::to_session_json(session.options().canvas, session.log()) + "\n"); !s)
      return fail(s.error().message);
  }
  if (session.scene().size() == 0) return fail(path + ": the session leaves an empty scene: nothing to write");
  return finish(session, out, {{"input", path}, {"mode", "blobs"}, {"operations", log}}, ms);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inkshape: sketch-based modelling on files (sketch/1 and session/1 documents in, meshes out)"};
  app.require_subcommand(1);

  std::string sketch_path, mode;
  Outputs inflate_out;
  auto* inflate = app.add_subcommand("inflate", "inflate every closed stroke of a sketch into a blob, with automatic hierarchy (seed ch. 4)");
  inflate->add_option("SKETCH", sketch_path, "sketch/1 JSON document")->required()->check(CLI::ExistingFile);
  inflate->add_option("--mode", mode, "modelling mode (blobs; default: the sketch's own mode)")->check(CLI::IsMember({"blobs", "contour", "curves"}));
  inflate->add_option("-o,--output", inflate_out.meshes, "mesh file(s) to write: .obj, .ply, .stl or .glb")->required();
  inflate->add_option("--report", inflate_out.report, "JSON report: per part vertex/face counts, closed, manifold, genus, parent; timings");

  std::string session_path, save;
  Outputs run_out;
  auto* run = app.add_subcommand("run", "replay a session/1 document (strokes and operations) and write the model");
  run->add_option("SESSION", session_path, "session/1 (or sketch/1) JSON document")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", run_out.meshes, "mesh file(s) to write: .obj, .ply, .stl or .glb")->required();
  run->add_option("--report", run_out.report, "JSON report (as for inflate)");
  run->add_option("--save", save, "write the session as replayed (session/1) to this file");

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
  if (*inflate) return cmd_inflate(sketch_path, mode, inflate_out);
  if (*run) return cmd_run(session_path, run_out, save);
  return 0;
}
