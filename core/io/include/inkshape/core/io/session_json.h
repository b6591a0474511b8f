#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core {

/// A `session/1` document: a `sketch/1` (canvas, mode, strokes) plus the operations of a modelling
/// session in order. Its strokes are inflated first, as if each were a "stroke" operation. Format:
/// README "Session documents".
struct SessionDocument {
  Sketch sketch;
  std::vector<Operation> operations;
};

/// Parses `session/1` (or plain `sketch/1`: strokes, no operations). Throws InvalidInput naming
/// what is wrong, with the operation's index.
SessionDocument parse_session_json(std::string_view text);

/// Writes a session's log as `session/1`, numbers exact so that a replay gives the same meshes.
std::string to_session_json(const Canvas& canvas, const std::vector<Operation>& operations);

/// Applies a document's strokes and operations to a new session, in order. Throws what the failing
/// operation throws, its message prefixed with its index and name.
Session replay_session(const SessionDocument& doc, SessionOptions options = {});

}  // namespace inkshape::core
