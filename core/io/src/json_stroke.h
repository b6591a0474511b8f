#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "inkshape/core/sketch/sketch.h"
#include "inkshape/core/sketch/stroke.h"

namespace inkshape::core::detail {

using nlohmann::json;

/// A finite number at `where`. Throws InvalidInput naming the place.
double finite_number(const json& v, const std::string& where);

/// Canvas pixels lie within this of the origin (docs/formats.md): 15 times the largest canvas. A
/// point far beyond it is no drawing's, and would make resampling and fits allocate without end.
inline constexpr double kMaxCanvasCoordinate = 1e6;

/// A canvas coordinate (pixels) at `where`: finite and within kMaxCanvasCoordinate. Throws
/// InvalidInput naming the place.
double canvas_coordinate(const json& v, const std::string& where);

/// A stroke object of `sketch/1` ({"points": [[x, y], ...], "pressure": [...], "t": [...]}).
/// Throws InvalidInput naming `where`.
Stroke stroke_from_json(const json& s, const std::string& where);

/// The `sketch/1` fields of a document (canvas, mode, strokes), shared by sketches and sessions.
Sketch sketch_fields_from_json(const json& doc);

enum class Precision { compact, exact };
json stroke_to_json(const Stroke& s, Precision precision);

}  // namespace inkshape::core::detail
