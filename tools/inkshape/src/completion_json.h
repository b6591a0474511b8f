#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::cli {

/// `complete --json`: the drawing's tees and cusps, the pairs the rules turned down, and each
/// configuration's hidden contours (Bezier control points, labels), hidden cusps and labeled edges.
nlohmann::json completion_json(const core::FiguralCompletion& f, const std::string& input, double ms);

/// `complete --json` of a drawing that cannot be completed: its reason, by name, and the message.
nlohmann::json completion_error_json(const std::string& input, const core::UncompletableDrawing& e);

}  // namespace inkshape::cli
