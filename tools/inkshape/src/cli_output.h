#pragma once

// What every inkshape command shares: failing with a reason, reading a document, applying
// operations with progress, and writing the meshes and the JSON report.
#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "inkshape/core/scene/scene.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"
#include "inkshape/util/expected.h"
#include "inkshape/util/text_file.h"

namespace inkshape::cli {

namespace core = inkshape::core;
using nlohmann::json;

/// Prints "inkshape: MESSAGE" on stderr and returns the exit status of a failed command.
int fail(const std::string& message);

/// Reads and parses a document; the error names the file and says why (a core InvalidInput).
template <class Parse>
auto load_document(const std::string& path, Parse parse) -> Expected<decltype(parse(std::string_view{}))> {
  auto text = util::read_text_file(path);
  if (!text) return text.error();
  try {
    return parse(*text);
  } catch (const core::InvalidInput& e) {
    return make_error(path + ": " + e.what());
  }
}

/// Milliseconds since `since`, for the report's stage timings.
double elapsed_ms(std::chrono::steady_clock::time_point since);

/// The files a modelling command writes: meshes (by extension) and an optional JSON report.
struct Outputs {
  std::vector<std::string> meshes;
  std::string report;
};

/// Exports the scene to every requested file and writes the report with every part's topology;
/// all writes are atomic, so a failure leaves no partial file.
int finish(const core::Scene& scene, const Outputs& out, json report, double model_ms);

/// A session operation and where it came from in its document ("operations[3]").
using SourcedOperation = std::pair<std::string, core::Operation>;

/// The strokes of a document as operations, each named by its place ("strokes[3]").
std::vector<SourcedOperation> stroke_operations(const std::vector<core::Stroke>& strokes);

/// What replaying a document gave: the session, each operation's log entry, and the time taken.
struct Replay {
  core::Session session;
  json log = json::array();
  double model_ms = 0;
};

/// A session on `canvas` (blob depth from the pen's pressure when asked, docs/implicit_surfaces.md
/// §6) with `ops` applied in order, progress on stderr; nothing when one fails, whose reason and
/// place are printed.
std::optional<Replay> replay(const core::Canvas& canvas, bool pressure_depth, const std::vector<SourcedOperation>& ops);

}  // namespace inkshape::cli
