#pragma once

#include <string>
#include <vector>

namespace inkshape::viewer {

/// The status line at the bottom of the view: mode and status text, drawn with a TrueType font
/// (DejaVu Sans, baked once with stb_truetype). Without the font file it draws nothing and says
/// so once; the window title still carries the status.
class StatusText {
 public:
  StatusText();
  ~StatusText();
  bool available() const { return texture_ != 0; }
  void draw(const std::string& text, int width, int height);

 private:
  struct Glyph {
    float x0, y0, x1, y1;  // texture box, pixels
    float xoff, yoff, advance;
  };
  unsigned texture_ = 0, program_ = 0, vao_ = 0, vbo_ = 0;
  std::vector<Glyph> glyphs_;  // ASCII 32..126
  static constexpr int kAtlas = 512;
};

}  // namespace inkshape::viewer
