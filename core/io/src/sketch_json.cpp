#include "inkshape/core/io/sketch_json.h"

#include <cmath>

#include "inkshape/core/sketch/errors.h"

#include "json_stroke.h"

namespace inkshape::core {

using nlohmann::json;

Sketch parse_sketch_json(std::string_view text) {
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) throw InvalidInput("sketch: not valid JSON");
  if (!doc.is_object()) throw InvalidInput("sketch: expected a JSON object");
  const auto tag = doc.find("inkshape");
  if (tag == doc.end() || !tag->is_string() || tag->get<std::string>().rfind("sketch/1", 0) != 0)
    throw InvalidInput("sketch: missing \"inkshape\": \"sketch/1\"");
  return detail::sketch_fields_from_json(doc);
}

std::string to_sketch_json(const Sketch& sketch) {
  json doc = {{"inkshape", "sketch/1"},
              {"canvas", {{"width", sketch.canvas.width}, {"height", sketch.canvas.height}}},
              {"mode", std::string(mode_name(sketch.mode))}};
  json strokes = json::array();
  for (const Stroke& st : sketch.strokes) strokes.push_back(detail::stroke_to_json(st, detail::Precision::compact));
  doc["strokes"] = strokes;
  return doc.dump();
}

}  // namespace inkshape::core
