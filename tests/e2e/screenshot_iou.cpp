// Compares a viewer screenshot with a sketch: the intersection over union between the pixels that
// are not background and the filled strokes (even-odd), same canvas. Prints it and exits 0 when
// it is at least the threshold.
//   screenshot_iou SHOT.png SKETCH.json THRESHOLD
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "inkshape/core/io/sketch_json.h"

#include "png_read.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: screenshot_iou SHOT.png SKETCH.json THRESHOLD\n");
    return 2;
  }
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  if (!inkshape::test::read_png(argv[1], w, h, rgb)) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 2;
  }
  std::ifstream in(argv[2]);
  std::stringstream ss;
  ss << in.rdbuf();
  const auto sketch = inkshape::core::parse_sketch_json(ss.str());
  if (sketch.canvas.width != w || sketch.canvas.height != h) {
    std::fprintf(stderr, "screenshot is %dx%d, canvas %dx%d\n", w, h, sketch.canvas.width, sketch.canvas.height);
    return 1;
  }
  // Background: the top-left pixel's colour (the viewer's clear colour).
  const int br = rgb[0], bg = rgb[1], bb = rgb[2];
  std::size_t inter = 0, uni = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* p = &rgb[(static_cast<std::size_t>(y) * w + x) * 3];
      const bool drawn = std::abs(p[0] - br) + std::abs(p[1] - bg) + std::abs(p[2] - bb) > 12;
      bool filled = false;
      const double qx = x + 0.5, qy = y + 0.5;
      for (const auto& s : sketch.strokes) {
        bool inside = false;
        const auto& pts = s.points;
        for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++)
          if ((pts[i].y > qy) != (pts[j].y > qy) &&
              qx < (pts[j].x - pts[i].x) * (qy - pts[i].y) / (pts[j].y - pts[i].y) + pts[i].x)
            inside = !inside;
        filled = filled || inside;
      }
      inter += drawn && filled;
      uni += drawn || filled;
    }
  const double iou = uni ? static_cast<double>(inter) / static_cast<double>(uni) : 1.0;
  const double threshold = std::atof(argv[3]);
  std::printf("IoU %.4f (threshold %.2f)\n", iou, threshold);
  return iou >= threshold ? 0 : 1;
}
