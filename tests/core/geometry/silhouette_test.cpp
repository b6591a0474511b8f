#include "inkshape/core/geometry/silhouette.h"

#include <random>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

// A closed octahedron of radius r (world units) at c, faces wound outwards.
Mesh octahedron(const Eigen::Vector3d& c, double r) {
  Mesh m;
  const double axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& d : axes) m.positions.push_back(c + r * Eigen::Vector3d(d[0], d[1], d[2]));
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

// The oracle: a pixel is covered when its centre lies in the projected octahedron, a square
// turned 45 degrees (|x| + |y| <= r in canvas pixels), tested per pixel.
bool in_octahedron(const View& view, const Eigen::Vector3d& c, double r, int x, int y) {
  const Eigen::Vector3d o = view.world_to_canvas(c);
  const double rp = r * view.pixels_per_unit();
  return std::abs(x + 0.5 - o.x()) + std::abs(y + 0.5 - o.y()) < rp - 1e-9;
}

// A random mask of the canvas, held in the window [wx0, wx1] x [wy0, wy1].
Silhouette random_mask(std::mt19937& rng, int w, int h, int wx0, int wy0, int wx1, int wy1) {
  Silhouette s;
  s.width = w, s.height = h, s.window_x = wx0, s.window_y = wy0, s.window_width = wx1 - wx0 + 1;
  s.covered.assign(static_cast<std::size_t>(s.window_width) * (wy1 - wy0 + 1), 0);
  s.x0 = w, s.y0 = h;
  std::bernoulli_distribution on(0.4);
  for (int y = wy0; y <= wy1; ++y)
    for (int x = wx0; x <= wx1; ++x)
      if (on(rng)) {
        s.covered[static_cast<std::size_t>(y - wy0) * s.window_width + (x - wx0)] = 1;
        s.x0 = std::min(s.x0, x), s.x1 = std::max(s.x1, x), s.y0 = std::min(s.y0, y), s.y1 = std::max(s.y1, y);
      }
  return s;
}

TEST(Silhouette, ACoveredPixelIsOneWhoseCentreIsInTheProjection) {
  const View view{};
  // Off the pixel grid, so that no pixel centre lies on an edge.
  const Eigen::Vector3d c = view.canvas_delta_to_world(40.3, -25.2);
  const double r = 120.37 / view.pixels_per_unit();
  const Silhouette s = rasterize_silhouette(octahedron(c, r), view);
  std::size_t wrong = 0, covered = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      covered += in_octahedron(view, c, r, x, y) ? 1 : 0;
      wrong += s.at(x, y) != in_octahedron(view, c, r, x, y) ? 1 : 0;
    }
  EXPECT_GT(covered, 25'000u);  // 2 r^2 = 28,800 px
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(s.area(), covered);
}

TEST(Silhouette, AClippedMaskHoldsItsWindowAndAgreesWithTheWholeOne) {
  const View view{};
  const Mesh m = octahedron(Eigen::Vector3d::Zero(), 150 / view.pixels_per_unit());
  const Silhouette whole = rasterize_silhouette(m, view);
  const PixelBox clip{300, 250, 520, 400};
  const Silhouette part = rasterize_silhouette(m, view, &clip);
  EXPECT_EQ(part.covered.size(), std::size_t{221} * 151);  // the window alone, not the canvas
  for (int y = 0; y < view.canvas.height; y += 3)
    for (int x = 0; x < view.canvas.width; x += 3) {
      const bool inside = x >= clip.x0 && x <= clip.x1 && y >= clip.y0 && y <= clip.y1;
      ASSERT_EQ(part.at(x, y), inside && whole.at(x, y)) << x << "," << y;
    }
  const PixelBox b = projected_bounds(m, view);
  EXPECT_LE(b.x0, whole.x0);
  EXPECT_GE(b.x1, whole.x1);
  EXPECT_LE(b.y0, whole.y0);
  EXPECT_GE(b.y1, whole.y1);
}

TEST(Silhouette, OverlapAndDilationOfWindowedMasksCountPixelByPixel) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::uniform_int_distribution<int> at(0, 90);
    const int ax = at(rng), ay = at(rng), bx = at(rng), by = at(rng);
    const Silhouette a = random_mask(rng, 160, 140, ax, ay, ax + 13 + trial, ay + 40);
    const Silhouette b = random_mask(rng, 160, 140, bx, by, bx + 50, by + 7 + trial);
    std::size_t both = 0;
    for (int y = 0; y < 140; ++y)
      for (int x = 0; x < 160; ++x) both += a.at(x, y) && b.at(x, y) ? 1 : 0;
    EXPECT_EQ(overlap_area(a, b), both) << trial;
    const Silhouette grown = dilate(a, 3);
    for (int y = 0; y < 140; ++y)
      for (int x = 0; x < 160; ++x) {
        bool near = false;
        for (int dy = -3; dy <= 3 && !near; ++dy)
          for (int dx = -3; dx <= 3 && !near; ++dx) near = dx * dx + dy * dy <= 9 && a.at(x + dx, y + dy);
        ASSERT_EQ(grown.at(x, y), near) << trial << ": " << x << "," << y;
      }
  }
}

}  // namespace
}  // namespace inkshape::core
