#pragma once

// A drawn closed stroke filled into a canvas-sized mask: the oracle blob silhouettes are
// compared with (tests and tests/bench/mesh_options_compare.cpp).
#include <cstddef>

#include "inkshape/core/geometry/silhouette.h"
#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core::test_fixtures {

/// The filled stroke, rasterized independently of the mesh code: even-odd point-in-polygon at
/// each pixel centre.
inline Silhouette fill_stroke(const Stroke& s, const Canvas& canvas) {
  Silhouette m;
  m.width = canvas.width;
  m.height = canvas.height;
  m.covered.assign(static_cast<std::size_t>(m.width) * m.height, 0);
  m.x0 = 0, m.y0 = 0, m.x1 = m.width - 1, m.y1 = m.height - 1;
  const auto& p = s.points;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      const double qx = x + 0.5, qy = y + 0.5;
      bool in = false;
      for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
        if ((p[i].y > qy) != (p[j].y > qy) && qx < (p[j].x - p[i].x) * (qy - p[i].y) / (p[j].y - p[i].y) + p[i].x)
          in = !in;
      m.covered[static_cast<std::size_t>(y) * m.width + x] = in;
    }
  return m;
}

}  // namespace inkshape::core::test_fixtures
