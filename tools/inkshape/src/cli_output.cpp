#include "cli_output.h"

#include <cstdio>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/io/scene_export.h"
#include "inkshape/core/sketch/counted.h"

namespace inkshape::cli {

int fail(const std::string& message) {
  std::fprintf(stderr, "inkshape: %s\n", message.c_str());
  return 1;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

namespace {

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

/// The log entry and the progress line of one applied operation.
json operation_entry(const core::Operation& op, const core::OperationResult& r, std::string& line) {
  json entry = {{"op", r.operation}, {"ms", r.milliseconds}, {"created", r.created}, {"removed", r.removed}};
  for (const auto& [stage, ms] : r.stages) entry[stage] = ms;
  line += r.operation;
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
  line += ms;
  return entry;
}

/// Applies operations with progress on stderr, logging each into `log`; the first failure stops
/// with its reason and where it was.
bool apply_all(core::Session& session, const std::vector<SourcedOperation>& ops, json& log) {
  std::size_t i = 0;
  for (const auto& [where, op] : ops) {
    ++i;
    try {
      const core::OperationResult r = session.apply(op);
      std::string line = "[" + std::to_string(i) + "/" + std::to_string(ops.size()) + "] ";
      log.push_back(operation_entry(op, r, line));
      std::fprintf(stderr, "%s\n", line.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "inkshape: %s (%s): %s\n", where.c_str(), core::operation_name(op).c_str(), e.what());
      return false;
    }
  }
  return true;
}

}  // namespace

int finish(const core::Scene& scene, const Outputs& out, json report, double model_ms) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const std::string& path : out.meshes) {
    std::string bytes;
    try {
      bytes = core::export_scene(scene, core::mesh_format_for(path));
    } catch (const std::exception& e) {
      return fail(path + ": " + e.what());
    }
    if (auto s = util::write_file_atomic(path, bytes); !s) return fail(s.error().message);
    std::fprintf(stderr, "wrote %s (%s, %zu bytes)\n", path.c_str(), core::counted(scene.size(), "part").c_str(),
                 bytes.size());
  }
  json parts = json::array();
  for (core::PartId id : scene.ids()) parts.push_back(part_report(scene, id));
  report["parts"] = parts;
  report["stages"] = {{"model_ms", model_ms}, {"export_ms", elapsed_ms(t0)}};
  if (!out.report.empty()) {
    if (auto s = util::write_file_atomic(out.report, report.dump(2) + "\n"); !s) return fail(s.error().message);
  }
  return 0;
}

std::vector<SourcedOperation> stroke_operations(const std::vector<core::Stroke>& strokes) {
  std::vector<SourcedOperation> ops;
  for (std::size_t i = 0; i < strokes.size(); ++i)
    ops.emplace_back("strokes[" + std::to_string(i) + "]", core::op::StrokeOp{strokes[i]});
  return ops;
}

std::optional<Replay> replay(const core::Canvas& canvas, bool pressure_depth, const std::vector<SourcedOperation>& ops) {
  core::SessionOptions options;
  options.canvas = canvas;
  options.blobs.inflation.pressure_depth = pressure_depth;
  Replay r{core::Session(options)};
  const auto t0 = std::chrono::steady_clock::now();
  if (!apply_all(r.session, ops, r.log)) return std::nullopt;
  r.model_ms = elapsed_ms(t0);
  return r;
}


}  // namespace inkshape::cli
