#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "inkshape/core/sketch/stroke.h"

namespace inkshape::core {

/// Canvas size in pixels; the design's default is 1024 x 768 (docs/coordinates.md).
struct Canvas {
  int width = 1024;
  int height = 768;
  friend bool operator==(const Canvas&, const Canvas&) = default;
};

/// The three modelling systems of the seed: contour inflation (chapter 3), constructive blobs
/// (chapter 4) and multi-view curves (chapter 5).
enum class Mode { contour, blobs, curves };

/// The mode as documents spell it ("contour", "blobs", "curves").
std::string_view mode_name(Mode mode);

/// The mode a document names, or nothing for an unknown name.
std::optional<Mode> parse_mode(std::string_view name);

/// A `sketch/1` document: strokes on a canvas and the modelling mode they are meant for.
struct Sketch {
  Canvas canvas;
  Mode mode = Mode::contour;
  std::vector<Stroke> strokes;
  friend bool operator==(const Sketch&, const Sketch&) = default;
};

}  // namespace inkshape::core
