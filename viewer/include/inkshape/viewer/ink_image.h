#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "inkshape/core/sketch/sketch.h"
#include "inkshape/util/expected.h"

namespace inkshape::viewer {

/// An 8-bit RGB image, row-major, top row first.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

struct InkStyle {
  double min_width_px = 1.0;  // at zero pressure
  double max_width_px = 5.0;  // at full pressure
  std::uint8_t background[3] = {250, 250, 247};
  std::uint8_t pen[3] = {25, 30, 60};
  std::uint8_t eraser[3] = {200, 60, 60};
};

/// Draws a sketch's strokes as ink on its canvas, with width following pressure
/// (anti-aliased round-capped segments).
Image draw_sketch(const core::Sketch& sketch, const InkStyle& style = {});

/// Writes an image as PNG; the error names the path and what failed (a full disk among them).
Expected<void> write_png(const Image& image, const std::string& path);

}  // namespace inkshape::viewer
