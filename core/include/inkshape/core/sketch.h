#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "inkshape/core/stroke.h"

namespace inkshape::core {

/// Canvas size in pixels; the design's default is 1024 x 768.
struct Canvas {
  int width = 1024;
  int height = 768;
  friend bool operator==(const Canvas&, const Canvas&) = default;
};

/// A `sketch/1` document: strokes on a canvas and the modelling mode they are meant for.
struct Sketch {
  Canvas canvas;
  std::string mode = "contour";  // contour | blobs | curves
  std::vector<Stroke> strokes;
  friend bool operator==(const Sketch&, const Sketch&) = default;
};

/// Parses a `sketch/1` JSON document. Throws InvalidInput naming what is wrong and where.
Sketch parse_sketch_json(std::string_view text);

/// Serializes a sketch as `sketch/1` JSON; `pressure` and `t` are written for strokes that have them.
std::string to_sketch_json(const Sketch& sketch);

}  // namespace inkshape::core
