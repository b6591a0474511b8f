#pragma once

#include <string>
#include <string_view>

#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core {

/// Parses a `sketch/1` JSON document (docs/formats.md). Throws InvalidInput naming what is wrong
/// and where.
Sketch parse_sketch_json(std::string_view text);

/// Serializes a sketch as `sketch/1` JSON; `pressure` and `t` are written for strokes that have them.
std::string to_sketch_json(const Sketch& sketch);

}  // namespace inkshape::core
