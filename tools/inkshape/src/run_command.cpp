#include "run_command.h"

#include "inkshape/core/io/session_json.h"

namespace inkshape::cli {

int run_command(const std::string& path, const Outputs& out, const std::string& save, bool pressure_depth) {
  auto loaded = load_document(path, core::parse_session_json);
  if (!loaded) return fail(loaded.error().message);
  const core::SessionDocument& doc = *loaded;
  std::vector<SourcedOperation> ops = stroke_operations(doc.sketch.strokes);
  for (std::size_t i = 0; i < doc.operations.size(); ++i)
    ops.emplace_back("operations[" + std::to_string(i) + "]", doc.operations[i]);
  const auto r = replay(doc.sketch.canvas, pressure_depth, ops);
  if (!r) return 1;
  const core::Session& session = r->session;
  if (!save.empty()) {
    const std::string text = core::to_session_json(session.options().canvas, session.log()) + "\n";
    if (auto s = util::write_file_atomic(save, text); !s) return fail(s.error().message);
  }
  if (session.scene().size() == 0) return fail(path + ": the session leaves an empty scene: nothing to write");
  return finish(session.scene(), out, {{"input", path}, {"mode", "blobs"}, {"operations", r->log}}, r->model_ms);
}

}  // namespace inkshape::cli
