#include "json_stroke.h"

#include <cmath>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core::detail {

using nlohmann::json;

double finite_number(const json& v, const std::string& where) {
  if (!v.is_number()) throw InvalidInput(where + ": expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InvalidInput(where + ": not a finite number");
  return d;
}

double canvas_coordinate(const json& v, const std::string& where) {
  const double d = finite_number(v, where);
  if (std::abs(d) > kMaxCanvasCoordinate)
    throw InvalidInput(where + ": " + std::to_string(d) + " px is off any canvas (at most 1e6 px from the origin)");
  return d;
}

Stroke stroke_from_json(const json& s, const std::string& where) {
  if (!s.is_object() || !s.contains("points") || !s["points"].is_array())
    throw InvalidInput(where + ": expected an object with a \"points\" array");
  Stroke stroke;
  const json& pts = s["points"];
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const json& p = pts[i];
    const std::string pw = where + ".points[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() < 2) throw InvalidInput(pw + ": expected [x, y]");
    stroke.points.push_back({canvas_coordinate(p[0], pw), canvas_coordinate(p[1], pw), 1.0, 0.0});
  }
  auto per_point = [&](const char* key, auto assign) {
    if (!s.contains(key) || s[key].is_null()) return false;
    const json& a = s[key];
    if (!a.is_array() || a.size() != pts.size())
      throw InvalidInput(where + "." + key + ": expected one number per point");
    for (std::size_t i = 0; i < a.size(); ++i)
      assign(stroke.points[i], finite_number(a[i], where + "." + key + "[" + std::to_string(i) + "]"));
    return true;
  };
  stroke.has_pressure = per_point("pressure", [&](StrokePoint& p, double v) {
    if (v < 0 || v > 1) throw InvalidInput(where + ".pressure: values must lie in [0, 1]");
    p.pressure = v;
  });
  stroke.has_time = per_point("t", [](StrokePoint& p, double v) { p.t = v; });
  if (s.contains("tool") && s["tool"] == "eraser") stroke.tool = Tool::eraser;
  return stroke;
}

Sketch sketch_fields_from_json(const json& doc) {
  Sketch sk;
  if (doc.contains("canvas")) {
    const json& c = doc["canvas"];
    if (!c.is_object() || !c.contains("width") || !c.contains("height"))
      throw InvalidInput("canvas: expected {\"width\": W, \"height\": H}");
    const double w = finite_number(c["width"], "canvas.width");
    const double h = finite_number(c["height"], "canvas.height");
    if (w < 1 || h < 1 || w > 1 << 16 || h > 1 << 16) throw InvalidInput("canvas: size out of range");
    sk.canvas = {static_cast<int>(w), static_cast<int>(h)};
  }
  if (doc.contains("mode")) {
    if (!doc["mode"].is_string()) throw InvalidInput("mode: expected a string");
    const std::string name = doc["mode"].get<std::string>();
    const std::optional<Mode> mode = parse_mode(name);
    if (!mode) throw InvalidInput("mode: expected contour, blobs or curves, got \"" + name + "\"");
    sk.mode = *mode;
  }
  if (!doc.contains("strokes") || !doc["strokes"].is_array()) throw InvalidInput("sketch: missing \"strokes\" array");
  const json& strokes = doc["strokes"];
  for (std::size_t i = 0; i < strokes.size(); ++i)
    sk.strokes.push_back(detail::stroke_from_json(strokes[i], "strokes[" + std::to_string(i) + "]"));
  return sk;
}

json stroke_to_json(const Stroke& s, Precision precision) {
  // Compact: canvas pixels to 1/100 px and pressure to 1e-5 keep files small and exact enough.
  // Exact: every double as it is (sessions must replay to the same meshes).
  auto q = [&](double v, double step) { return precision == Precision::exact ? v : std::round(v / step) * step; };
  json pts = json::array(), pr = json::array(), t = json::array();
  for (const StrokePoint& p : s.points) {
    pts.push_back({q(p.x, 0.01), q(p.y, 0.01)});
    pr.push_back(q(p.pressure, 1e-5));
    t.push_back(q(p.t, 1e-6));
  }
  json js = {{"points", pts}};
  if (s.has_pressure) js["pressure"] = pr;
  if (s.has_time) js["t"] = t;
  if (s.tool == Tool::eraser) js["tool"] = "eraser";
  return js;
}

}  // namespace inkshape::core::detail
