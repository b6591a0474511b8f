#include "inkshape/viewer/ink_image.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <png.h>

namespace inkshape::viewer {
namespace {

double segment_distance(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double qx = ax + t * dx - px, qy = ay + t * dy - py;
  return std::sqrt(qx * qx + qy * qy);
}

void blend(Image& img, int x, int y, const std::uint8_t* c, double a) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height || a <= 0) return;
  std::uint8_t* p =
      &img.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 3];
  a = std::min(a, 1.0);
  for (int k = 0; k < 3; ++k) {
    const double v = p[k] * (1 - a) + c[k] * a;
    p[k] = static_cast<std::uint8_t>(std::lround(std::min(v, 255.0)));
  }
}

}  // namespace

Image draw_sketch(const core::Sketch& sketch, const InkStyle& style) {
  Image img;
  img.width = std::max(1, sketch.canvas.width);
  img.height = std::max(1, sketch.canvas.height);
  img.rgb.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 3);
  for (std::size_t i = 0; i < img.rgb.size(); i += 3)
    std::copy(style.background, style.background + 3, img.rgb.begin() + static_cast<std::ptrdiff_t>(i));
  for (const core::Stroke& s : sketch.strokes) {
    const std::uint8_t* color = s.tool == core::Tool::eraser ? style.eraser : style.pen;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const core::StrokePoint& a = s.points[i];
      const core::StrokePoint& b = s.points[i + 1 < s.points.size() ? i + 1 : i];
      const double pr = s.has_pressure ? (a.pressure + b.pressure) / 2 : 0.5;
      const double r = (style.min_width_px + (style.max_width_px - style.min_width_px) * pr) / 2;
      const int x0 = static_cast<int>(std::floor(std::min(a.x, b.x) - r - 1));
      const int x1 = static_cast<int>(std::ceil(std::max(a.x, b.x) + r + 1));
      const int y0 = static_cast<int>(std::floor(std::min(a.y, b.y) - r - 1));
      const int y1 = static_cast<int>(std::ceil(std::max(a.y, b.y) + r + 1));
      for (int y = std::max(0, y0); y <= std::min(img.height - 1, y1); ++y)
        for (int x = std::max(0, x0); x <= std::min(img.width - 1, x1); ++x) {
          const double d = segment_distance(x + 0.5, y + 0.5, a.x, a.y, b.x, b.y);
          // Coverage falls off over one pixel at the edge; overlapping segments saturate.
          const double cov = std::clamp(r + 0.5 - d, 0.0, 1.0);
          if (cov > 0) blend(img, x, y, color, cov * 0.5);
        }
    }
  }
  return img;
}

Expected<void> write_png(const Image& img, const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return make_error("cannot open " + path + " for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    std::fclose(f);
    png_destroy_write_struct(&png, &info);
    return make_error("libpng could not start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return make_error("libpng failed writing " + path);
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y)
    png_write_row(png, img.rgb.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) return make_error("failed to finish writing " + path + " (disk full?)");
  return Ok{};
}

}  // namespace inkshape::viewer
