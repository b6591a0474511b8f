#include "run_command.h"

#include "inkshape/core/io/session_json.h"

namespace inkshape::cli {

int run_command(const std::string& path, const Outputs& out, const std::string& save, bool pressure_depth) {
  auto loaded = load_document(path, core::parse_session_json);
  if (!loaded) return fail(loaded.error().message);
  const core::SessionDocument& doc = *loaded;
  core::SessionOptions options;
  options.canvas = doc.sketch.canvas;
  options.blobs.inflation.pressure_depth = pressure_depth;
  core::Session session(options);
  std::vector<SourcedOperation> ops;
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
    const std::string text = core::to_session_json(session.options().canvas, session.log()) + "\n";
    if (auto s = util::write_file_atomic(save, text); !s) return fail(s.error().message);
  }
  if (session.scene().size() == 0) return fail(path + ": the session leaves an empty scene: nothing to write");
  return finish(session.scene(), out, {{"input", path}, {"mode", "blobs"}, {"operations", log}}, ms);
}

}  // namespace inkshape::cli
