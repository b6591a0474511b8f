#include "inkshape/core/contour/layer_offset.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "inkshape/core/contour/embedding.h"

#include "../fidelity_measures.h"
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
// (heat flow has a maximum principle; the finite-element one only nearly, where triangles are
// obtuse: within 1 % of the range), keeps a constant, and takes the kinks out: the largest jump
// across an edge shrinks.
TEST(LayerOffset, SmoothingKeepsTheRangeAndFlattensTheKinks) {
  const Paneled p = paneled(labeled("bean"));
  const std::vector<double> e = embed_paneling(p.drawing, p.triangulation, p.paneling);
  const std::vector<double> raw = layer_offset(p.triangulation, p.paneling, e, {2.0, 1.0, 0.0});
  for (std::size_t v = 0; v < e.size(); ++v) EXPECT_DOUBLE_EQ(raw[v], 2.0 * e[v]);
  const std::vector<double> smooth = layer_offset(p.triangulation, p.paneling, e, {2.0, 1.0, 4.0});
  const auto [lo, hi] = std::minmax_element(raw.begin(), raw.end());
  auto jump = [&](const std::vector<double>& g) {
    double most = 0;
    for (const auto& t : p.paneling.triangles)
      for (int c = 0; c < 3; ++c) most = std::max(most, std::abs(g[t[c]] - g[t[(c + 1) % 3]]));
    return most;
  };
  for (double g : smooth) {
    EXPECT_GE(g, *lo - 0.01 * (*hi - *lo));
    EXPECT_LE(g, *hi + 0.01 * (*hi - *lo));
  }
  EXPECT_LT(jump(smooth), 0.5 * jump(raw));
  const std::vector<double> flat(e.size(), 0.25);
  for (double g : layer_offset(p.triangulation, p.paneling, flat, {1.0, 1.0, 4.0})) EXPECT_NEAR(g, 0.25, 1e-9);
}

// The offset as a surface of its own (depth = offset, at the inflation's scale): smoothed, it bends
// nowhere off the folds, where the rows beside the contours make the triangles change size. A
// graph Laplacian (weights 1 / length) is not consistent there and left bumps: 0.9 % of the
// bean's edges and 1.8 % of the tilted torus's bent more than 20 degrees; now 0 and 0.13 %
// (docs/contour_surfaces.md §5).
TEST(LayerOffset, SmoothingAddsNoBumpsWhereTheTrianglesChangeSize) {
  for (const LabeledDrawing& d : {labeled("bean"), tilted_torus()}) {
    const Paneled p = paneled(d);
    const std::vector<double> e = embed_paneling(p.drawing, p.triangulation, p.paneling);
    const std::vector<double> z = layer_offset(p.triangulation, p.paneling, e, {100.0, 3.0, 4.0});
    std::vector<Eigen::Vector3d> q;
    for (std::size_t v = 0; v < z.size(); ++v) {
      const Eigen::Vector2d& xy = p.triangulation.points[static_cast<std::size_t>(p.paneling.point[v])];
      q.emplace_back(xy.x(), xy.y(), z[v]);
    }
    std::size_t bent = 0;
    for (const auto& [a, b] : fidelity::bent_edges(q, p.paneling.triangles, 20))
      bent += !p.paneling.on_fold[a] && !p.paneling.on_fold[b];
    const double edges = 1.5 * static_cast<double>(p.paneling.triangles.size());  // a closed surface
    EXPECT_LE(static_cast<double>(bent), 0.003 * edges);
  }
}

}  // namespace
}  // namespace inkshape::core
