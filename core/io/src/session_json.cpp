#include "inkshape/core/io/session_json.h"

#include <optional>

#include "inkshape/core/sketch/errors.h"

#include "json_stroke.h"

namespace inkshape::core {

namespace {

using detail::canvas_coordinate;
using detail::finite_number;
using nlohmann::json;

PartId part_id(const json& o, const char* key, const std::string& where, bool required) {
  if (!o.contains(key)) {
    if (required) throw InvalidInput(where + ": missing \"" + key + "\"");
    return kNoPart;
  }
  const double v = finite_number(o[key], where + "." + key);
  if (v < 0 || v != std::floor(v) || v > 4e9) throw InvalidInput(where + "." + key + ": expected a part id");
  return static_cast<PartId>(v);
}

/// "alternative": 1 the best (as `inkshape complete` numbers them), stored from 0.
int alternative(const json& o, const std::string& where) {
  if (!o.contains("alternative")) return 0;
  const double v = finite_number(o["alternative"], where + ".alternative");
  if (v < 1 || v != std::floor(v) || v > 64) throw InvalidInput(where + ".alternative: expected 1, 2, ...");
  return static_cast<int>(v) - 1;
}

Eigen::Vector3d vec3(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 3) throw InvalidInput(where + ": expected [x, y, z]");
  return {finite_number(v[0], where), finite_number(v[1], where), finite_number(v[2], where)};
}

/// `o[key]` as a canvas point [x, y] (pixels within kMaxCanvasCoordinate).
Eigen::Vector2d canvas_point(const json& o, const char* key, const std::string& where) {
  const std::string at = where + "." + key;
  if (!o.contains(key) || !o[key].is_array() || o[key].size() != 2) throw InvalidInput(at + ": expected [x, y]");
  return {canvas_coordinate(o[key][0], at), canvas_coordinate(o[key][1], at)};
}

/// {"op": "move_control_point", "part", "hidden", "piece", "control": 1-based, "position": [x, y]}.
op::MoveControlPoint move_control_point(const json& o, const std::string& where) {
  op::MoveControlPoint m;
  m.part = part_id(o, "part", where, false);
  auto index = [&](const char* key, int low, int high) {
    const double v = o.contains(key) ? finite_number(o[key], where + "." + key) : -1.0;
    if (v < low || v > high || v != std::floor(v))
      throw InvalidInput(where + "." + key + ": expected " + std::to_string(low) + " to " + std::to_string(high));
    return static_cast<int>(v);
  };
  m.move.hidden = index("hidden", 1, 1000) - 1;  // as `inkshape complete --json` lists them, from 1
  m.move.piece = index("piece", 1, 2) - 1;
  m.move.control = index("control", 1, 2);
  m.move.position = canvas_point(o, "position", where);
  return m;
}

/// The mode switch and the contour-mode operations (seed ch. 3), or nothing for another name.
std::optional<Operation> contour_operation(const std::string& name, const json& o, const std::string& where) {
  if (name == "mode") {
    const std::optional<Mode> m =
        o.contains("mode") && o["mode"].is_string() ? parse_mode(o["mode"].get<std::string>()) : std::nullopt;
    if (!m) throw InvalidInput(where + ".mode: expected blobs, contour or curves");
    return op::ModeOp{*m};
  }
  if (name == "contour_stroke") return op::ContourStroke{detail::stroke_from_json(o, where)};
  if (name == "complete") return op::Complete{alternative(o, where)};
  if (name == "choose_alternative")
    return op::ChooseAlternative{part_id(o, "part", where, false), alternative(o, where)};
  if (name == "move_control_point") return move_control_point(o, where);
  return std::nullopt;
}

/// A curve point's number (from 1) as its index.
int curve_point(const json& o, const char* key, const std::string& where) {
  if (!o.contains(key) || !o[key].is_number_integer() || o[key].get<long long>() < 1 ||
      o[key].get<long long>() > 1 << 24)
    throw InvalidInput(where + "." + key + ": expected the curve point's number, from 1");
  return static_cast<int>(o[key].get<long long>() - 1);
}

/// {"op": "move_point" | "translate_curve" | "shear", "part", "point", ["last"], "to": [x, y]}.
Operation curve_edit(const std::string& name, const json& o, const std::string& where) {
  const PartId part = part_id(o, "part", where, false);
  const int point = curve_point(o, "point", where);
  const Eigen::Vector2d to = canvas_point(o, "to", where);
  if (name == "shear") return op::Shear{part, point, to};
  if (name == "translate_curve") return op::TranslateCurve{part, point, to};
  return op::MovePoint{part, point, o.contains("last") ? curve_point(o, "last", where) : -1, to};
}

/// The curves-mode operations (seed ch. 5), or nothing for another name.
std::optional<Operation> curve_operation(const std::string& name, const json& o, const std::string& where) {
  if (name == "curve") return op::CurveStroke{detail::stroke_from_json(o, where)};
  if (name == "redraw") {
    op::Redraw r{part_id(o, "part", where, false), detail::stroke_from_json(o, where)};
    const std::string matching = o.value("matching", std::string("monotone"));
    if (matching != "monotone" && matching != "seed")
      throw InvalidInput(where + ".matching: expected monotone or seed");
    r.matching = matching == "seed" ? RedrawMatching::seed : RedrawMatching::monotone;
    return r;
  }
  if (name == "move_point" || name == "translate_curve" || name == "shear") return curve_edit(name, o, where);
  if (name == "cross_section")
    return op::CrossSectionOp{part_id(o, "part", where, false), curve_point(o, "point", where),
                              detail::stroke_from_json(o, where)};
  if (name == "cylinder") {
    op::Cylinder c{part_id(o, "part", where, false)};
    if (o.contains("radius")) c.radius = finite_number(o["radius"], where + ".radius");
    if (o.contains("end_scale")) c.end_scale = finite_number(o["end_scale"], where + ".end_scale");
    return c;
  }
  return std::nullopt;
}

/// A view's projection fields (seed §5.1.2 step 1).
void read_projection(const json& o, const std::string& where, op::ViewOp& v) {
  const std::string projection = o.value("projection", std::string("orthographic"));
  if (projection != "orthographic" && projection != "perspective")
    throw InvalidInput(where + ".projection: expected orthographic or perspective");
  v.projection = projection == "perspective" ? Projection::perspective : Projection::orthographic;
  if (o.contains("eye_distance")) v.eye_distance = finite_number(o["eye_distance"], where + ".eye_distance");
}

/// {"op": "view", "rotation" | "yaw", "pitch", "projection", "eye_distance"}.
op::ViewOp view_operation(const json& o, const std::string& where) {
  op::ViewOp v;
  if (o.contains("rotation")) {
    const json& r = o["rotation"];
    if (!r.is_array() || r.size() != 3) throw InvalidInput(where + ".rotation: expected 3 rows of 3 numbers");
    for (int i = 0; i < 3; ++i)
      v.rotation.row(i) = vec3(r[static_cast<std::size_t>(i)], where + ".rotation").transpose();
  } else {
    // Orbit angles: yaw about the world's y axis, then pitch about the view's x axis.
    const double yaw = o.contains("yaw") ? finite_number(o["yaw"], where + ".yaw") : 0.0;
    const double pitch = o.contains("pitch") ? finite_number(o["pitch"], where + ".pitch") : 0.0;
    const Eigen::Matrix3d world_to_view = (Eigen::AngleAxisd(pitch * M_PI / 180, Eigen::Vector3d::UnitX()) *
                                           Eigen::AngleAxisd(yaw * M_PI / 180, Eigen::Vector3d::UnitY()))
                                              .toRotationMatrix();
    v.rotation = world_to_view;
  }
  read_projection(o, where, v);
  return v;
}

/// {"op": "translate", "part", "dx", "dy", "plane": "view" | "ground", "from": [x, y]}.
op::Translate translate_operation(const json& o, const std::string& where) {
  op::Translate t;
  t.part = part_id(o, "part", where, false);
  t.dx = o.contains("dx") ? canvas_coordinate(o["dx"], where + ".dx") : 0.0;
  t.dy = o.contains("dy") ? canvas_coordinate(o["dy"], where + ".dy") : 0.0;
  const std::string plane = o.value("plane", std::string("view"));
  if (plane != "view" && plane != "ground") throw InvalidInput(where + ".plane: expected view or ground");
  t.ground = plane == "ground";
  if (o.contains("from")) t.from = canvas_point(o, "from", where);
  return t;
}

/// {"op": "rotate", "part", "axis": [x, y, z], "angle" (degrees), "pivot"}.
op::Rotate rotate_operation(const json& o, const std::string& where) {
  op::Rotate r;
  r.part = part_id(o, "part", where, false);
  if (o.contains("axis")) r.axis = vec3(o["axis"], where + ".axis");
  r.angle_deg = o.contains("angle") ? finite_number(o["angle"], where + ".angle") : 0.0;
  const std::string pivot = o.value("pivot", std::string("centre_of_mass"));
  if (pivot == "centre_of_mass")
    r.pivot = Pivot::centre_of_mass;
  else if (pivot == "parent_intersection")
    r.pivot = Pivot::parent_intersection;
  else
    throw InvalidInput(where + ".pivot: expected centre_of_mass or parent_intersection");
  return r;
}

Operation parse_operation(const json& o, const std::string& where) {
  if (!o.is_object() || !o.contains("op") || !o["op"].is_string())
    throw InvalidInput(where + ": expected {\"op\": NAME, ...}");
  const std::string name = o["op"].get<std::string>();
  if (name == "stroke") return op::StrokeOp{detail::stroke_from_json(o, where)};
  if (name == "view") return view_operation(o, where);
  if (name == "select") return op::Select{part_id(o, "part", where, false)};
  if (name == "translate") return translate_operation(o, where);
  if (name == "rotate") return rotate_operation(o, where);
  if (name == "symmetrize") return op::Symmetrize{part_id(o, "part", where, false)};
  if (name == "merge") {
    op::Merge m;
    if (!o.contains("parts") || !o["parts"].is_array())
      throw InvalidInput(where + ": merge needs \"parts\": [id, id, ...]");
    for (std::size_t i = 0; i < o["parts"].size(); ++i) {
      const json wrap = {{"part", o["parts"][i]}};
      m.parts.push_back(part_id(wrap, "part", where + ".parts[" + std::to_string(i) + "]", true));
    }
    return m;
  }
  if (name == "merge_guided") {
    op::MergeGuided m;
    if (!o.contains("parts") || !o["parts"].is_array() || o["parts"].size() != 2)
      throw InvalidInput(where + ": merge_guided needs \"parts\": [first, second]");
    m.first = part_id(json{{"p", o["parts"][0]}}, "p", where + ".parts[0]", true);
    m.second = part_id(json{{"p", o["parts"][1]}}, "p", where + ".parts[1]", true);
    m.guide = detail::stroke_from_json(o, where);
    return m;
  }
  if (name == "oversketch") return op::Oversketch{part_id(o, "part", where, false), detail::stroke_from_json(o, where)};
  if (name == "delete") return op::Delete{part_id(o, "part", where, false)};
  if (auto c = contour_operation(name, o, where)) return *c;
  if (auto c = curve_operation(name, o, where)) return *c;
  if (name == "undo") return op::Undo{};
  if (name == "redo") return op::Redo{};
  throw InvalidInput(where + ": unknown operation \"" + name + "\"");
}

/// A stroke's fields into an operation's object, every double as it is.
void stroke_into(json& o, const Stroke& s) {
  const json js = detail::stroke_to_json(s, detail::Precision::exact);
  for (auto it = js.begin(); it != js.end(); ++it) o[it.key()] = it.value();
}

void part_into(json& o, PartId p) {
  if (p != kNoPart) o["part"] = p;
}

/// The fields of the curves-mode operations (seed ch. 5).
void curve_fields(const Operation& operation, json& o) {
  if (auto* c = std::get_if<op::CurveStroke>(&operation)) stroke_into(o, c->stroke);
  if (auto* r = std::get_if<op::Redraw>(&operation)) {
    part_into(o, r->part);
    stroke_into(o, r->stroke);
    if (r->matching == RedrawMatching::seed) o["matching"] = "seed";
  }
  auto edit_into = [&](PartId part, int point, const Eigen::Vector2d& to) {
    part_into(o, part);
    o["point"] = point + 1;
    o["to"] = {to.x(), to.y()};
  };
  if (auto* m = std::get_if<op::MovePoint>(&operation)) {
    edit_into(m->part, m->point, m->to);
    if (m->last >= 0) o["last"] = m->last + 1;
  }
  if (auto* t = std::get_if<op::TranslateCurve>(&operation)) edit_into(t->part, t->point, t->to);
  if (auto* h = std::get_if<op::Shear>(&operation)) edit_into(h->part, h->point, h->to);
  if (auto* c = std::get_if<op::CrossSectionOp>(&operation)) {
    part_into(o, c->part);
    o["point"] = c->point + 1;
    stroke_into(o, c->stroke);
  }
  if (auto* c = std::get_if<op::Cylinder>(&operation)) {
    part_into(o, c->part);
    o["radius"] = c->radius;
    o["end_scale"] = c->end_scale;
  }
}

json operation_json(const Operation& operation) {
  json o = {{"op", operation_name(operation)}};
  if (auto* s = std::get_if<op::StrokeOp>(&operation)) stroke_into(o, s->stroke);
  if (auto* v = std::get_if<op::ViewOp>(&operation)) {
    json rows = json::array();
    for (int i = 0; i < 3; ++i) rows.push_back({v->rotation(i, 0), v->rotation(i, 1), v->rotation(i, 2)});
    o["rotation"] = rows;
    if (v->projection == Projection::perspective) {
      o["projection"] = "perspective";
      o["eye_distance"] = v->eye_distance;
    }
  }
  if (auto* s = std::get_if<op::Select>(&operation)) part_into(o, s->part);
  if (auto* t = std::get_if<op::Translate>(&operation)) {
    part_into(o, t->part);
    o["dx"] = t->dx;
    o["dy"] = t->dy;
    o["plane"] = t->ground ? "ground" : "view";
    if (t->ground) o["from"] = {t->from.x(), t->from.y()};
  }
  if (auto* r = std::get_if<op::Rotate>(&operation)) {
    part_into(o, r->part);
    o["axis"] = {r->axis.x(), r->axis.y(), r->axis.z()};
    o["angle"] = r->angle_deg;
    o["pivot"] = r->pivot == Pivot::centre_of_mass ? "centre_of_mass" : "parent_intersection";
  }
  if (auto* s = std::get_if<op::Symmetrize>(&operation)) part_into(o, s->part);
  if (auto* m = std::get_if<op::Merge>(&operation)) o["parts"] = m->parts;
  if (auto* m = std::get_if<op::MergeGuided>(&operation)) {
    o["parts"] = {m->first, m->second};
    stroke_into(o, m->guide);
  }
  if (auto* s = std::get_if<op::Oversketch>(&operation)) {
    part_into(o, s->part);
    stroke_into(o, s->target);
  }
  if (auto* d = std::get_if<op::Delete>(&operation)) part_into(o, d->part);
  if (auto* m = std::get_if<op::ModeOp>(&operation)) o["mode"] = std::string(mode_name(m->mode));
  if (auto* c = std::get_if<op::ContourStroke>(&operation)) stroke_into(o, c->stroke);
  if (auto* c = std::get_if<op::Complete>(&operation)) o["alternative"] = c->alternative + 1;
  if (auto* c = std::get_if<op::ChooseAlternative>(&operation)) {
    part_into(o, c->part);
    o["alternative"] = c->alternative + 1;
  }
  if (auto* c = std::get_if<op::MoveControlPoint>(&operation)) {
    part_into(o, c->part);
    o["hidden"] = c->move.hidden + 1;
    o["piece"] = c->move.piece + 1;
    o["control"] = c->move.control;
    o["position"] = {c->move.position.x(), c->move.position.y()};
  }
  curve_fields(operation, o);
  return o;
}

}  // namespace

SessionDocument parse_session_json(std::string_view text) {
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) throw InvalidInput("session: not valid JSON");
  if (!doc.is_object()) throw InvalidInput("session: expected a JSON object");
  const auto tag = doc.find("inkshape");
  const std::string t = tag != doc.end() && tag->is_string() ? tag->get<std::string>() : "";
  if (t.rfind("session/1", 0) != 0 && t.rfind("sketch/1", 0) != 0)
    throw InvalidInput("session: missing \"inkshape\": \"session/1\" (or \"sketch/1\")");
  SessionDocument out;
  if (!doc.contains("strokes")) doc["strokes"] = json::array();
  out.sketch = detail::sketch_fields_from_json(doc);
  if (doc.contains("operations")) {
    const json& ops = doc["operations"];
    if (!ops.is_array()) throw InvalidInput("operations: expected an array");
    for (std::size_t i = 0; i < ops.size(); ++i)
      out.operations.push_back(parse_operation(ops[i], "operations[" + std::to_string(i) + "]"));
  }
  return out;
}

std::string to_session_json(const Canvas& canvas, const std::vector<Operation>& operations) {
  json ops = json::array();
  for (const Operation& o : operations) ops.push_back(operation_json(o));
  json doc = {{"inkshape", "session/1"},
              {"canvas", {{"width", canvas.width}, {"height", canvas.height}}},
              {"mode", "blobs"},
              {"strokes", json::array()},
              {"operations", ops}};
  return doc.dump(1);
}

Session replay_session(const SessionDocument& doc, SessionOptions options) {
  options.canvas = doc.sketch.canvas;
  Session session(std::move(options));
  std::size_t index = 0;
  auto apply = [&](const Operation& o, const std::string& where) {
    try {
      session.apply(o);
    } catch (const InvalidInput& e) {
      throw InvalidInput(where + " (" + operation_name(o) + "): " + e.what());
    } catch (const InvalidOperation& e) {
      throw InvalidOperation(where + " (" + operation_name(o) + "): " + e.what());
    } catch (const NumericalFailure& e) {
      throw NumericalFailure(where + " (" + operation_name(o) + "): " + e.what());
    }
  };
  for (const Stroke& s : doc.sketch.strokes) apply(op::StrokeOp{s}, "strokes[" + std::to_string(index++) + "]");
  index = 0;
  for (const Operation& o : doc.operations) apply(o, "operations[" + std::to_string(index++) + "]");
  return session;
}

}  // namespace inkshape::core
