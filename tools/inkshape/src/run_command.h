#pragma once

#include <string>

#include "cli_output.h"

namespace inkshape::cli {

/// `inkshape run`: replays a session/1 document, strokes then operations, as the daemon recorded
/// them (docs/formats.md), writes the model and, with `save`, the session as replayed.
int run_command(const std::string& path, const Outputs& out, const std::string& save, bool pressure_depth);

}  // namespace inkshape::cli
