// libFuzzer target: session/1 documents (docs/formats.md) replayed through a Session, every
// operation of the three modes. The reader either gives a document or throws InvalidInput; each
// operation either succeeds or throws one of the core's documented exceptions (errors.h), and
// one that throws leaves the scene's parts, the mode and the history as they were. Documents are
// kept small (docs/fuzzing.md) so that a run does the real work of every operation quickly.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "inkshape/core/io/session_json.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"

namespace {

using namespace inkshape::core;

std::size_t points_in(const SessionDocument& doc) {
  std::size_t n = 0;
  for (const Stroke& s : doc.sketch.strokes) n += s.points.size();
  return n;
}

/// Applies `op`; false when it threw, after checking that the session is as it was.
bool apply_checked(Session& session, const Operation& op) {
  const auto ids = session.scene().ids();
  const Mode mode = session.mode();
  const bool undo = session.can_undo(), redo = session.can_redo();
  try {
    session.apply(op);
    return true;
  } catch (const InvalidInput&) {
  } catch (const InvalidOperation&) {
  } catch (const NumericalFailure&) {
  }
  if (session.scene().ids() != ids || session.mode() != mode || session.can_undo() != undo ||
      session.can_redo() != redo)
    __builtin_trap();  // a failed operation changed the session
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;
  SessionDocument doc;
  try {
    doc = parse_session_json(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const InvalidInput&) {
    return 0;
  }
  if (doc.sketch.strokes.size() > 8 || doc.operations.size() > 32 || points_in(doc) > 1000) return 0;
  SessionOptions options;
  options.canvas = doc.sketch.canvas;
  Session session(options);
  for (const Stroke& s : doc.sketch.strokes) apply_checked(session, op::StrokeOp{s});
  for (const Operation& op : doc.operations) apply_checked(session, op);
  return 0;
}
