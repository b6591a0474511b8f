#include "inkshape/core/contour/layer_offset.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "inkshape/core/contour/embedding.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The bean's back lobe and the tilted torus's far side are the body passing behind itself; two
// blobs one behind the other are two bodies (docs/contour_surfaces.md §5).
TEST(LayerOffset, ABodyPassingBehindItselfIsFolded) {
  for (const LabeledDrawing& d : {labeled("bean"), tilted_torus()}) {
    const Paneled p = paneled(d);
    for (double k : layer_factors(p.paneling, 3.0)) EXPECT_EQ(k, 3.0);
  }
  const Paneled two = paneled(labeled("two_blobs"));
  for (double k : layer_factors(two.paneling, 3.0)) EXPECT_EQ(k, 1.0);
}

// Unsmoothed, the offset is the embedding scaled; smoothed, it stays within the embedding's range
// (heat flow has a maximum principle), keeps a constant, and takes the kinks out: the largest jump
// across an edge shrinks.
TEST(LayerOffset, SmoothingKeepsTheRangeAndFlattensTheKinks) {
  const Paneled p = paneled(labeled("bean"));
  const std::vector<double> e = embed_paneling(p.drawing, p.triangulation, p.paneling);
  const std::vector<double> raw = layer_offset(p.triangulation, p.paneling, e, {2.0, 1.0, 0.0});
  for (std::size_t v = 0; v < e.size(); ++v) EXPECT_DOUBLE_EQ(raw[v], 2.0 * e[v]);
  const std::vector<double> smooth = layer_offset(p.triangulation, p.paneling, e, {2.0, 1.0, 150.0});
  const auto [lo, hi] = std::minmax_element(raw.begin(), raw.end());
  auto jump = [&](const std::vector<double>& g) {
    double most = 0;
    for (const auto& t : p.paneling.triangles)
      for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(g[t[c]] - g[t[(c + 1) % 3]]));
    return most;
  };
  for (double g : smooth) {
    EXPECT_GE(g, *lo - 1e-9);
    EXPECT_LE(g, *hi + 1e-9);
  }
  EXPECT_LT(jump(smooth), 0.5 * jump(raw));
  const std::vector<double> flat(e.size(), 0.25);
  for (double g : layer_offset(p.triangulation, p.paneling, flat, {1.0, 1.0, 150.0})) EXPECT_NEAR(g, 0.25, 1e-9);
}

}  // namespace
}  // namespace inkshape::core
