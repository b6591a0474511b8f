#pragma once

#include <cmath>
#include <string>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/scene/session.h"

#include "test_data.h"

namespace inkshape::core::test_fixtures {

inline Sketch sketch(const std::string& name) {
  return parse_sketch_json(test::read_file("sketches/" + name + ".json"));
}

/// A closed circle of n points in canvas pixels.
inline Stroke circle_stroke(double cx, double cy, double r, int n = 64, double turns = 1.0) {
  Stroke s;
  for (int i = 0; i <= n; ++i) {
    const double a = turns * 2 * M_PI * i / n;
    s.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return s;
}

/// An ellipse in canvas pixels.
inline Stroke ellipse_stroke(double cx, double cy, double rx, double ry, int n = 72) {
  Stroke s;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * M_PI * i / n;
    s.points.push_back({cx + rx * std::cos(a), cy + ry * std::sin(a)});
  }
  return s;
}

/// A polyline stroke.
inline Stroke line_stroke(std::initializer_list<std::pair<double, double>> pts) {
  Stroke s;
  for (auto [x, y] : pts) s.points.push_back({x, y});
  return s;
}

/// A session with every stroke of a bundled sketch inflated.
inline Session session_of(const std::string& name) {
  const Sketch sk = sketch(name);
  SessionOptions o;
  o.canvas = sk.canvas;
  Session s(o);
  for (const Stroke& st : sk.strokes) s.apply(op::StrokeOp{st});
  return s;
}

}  // namespace inkshape::core::test_fixtures
