#include "inkshape/core/contour/energy_inflation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/contour/embedding.h"
#include "inkshape/core/contour/stack_order.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// Monster Mash's check (docs/contour_surfaces.md §5): on a disc -Lap f = 4 gives f = r^2 - |x|^2,
// so sqrt(f) is a hemisphere: its top is the radius, and it rises vertically from the rim.
TEST(EnergyInflation, ADiscBecomesAHemisphereOnEachSide) {
  const Paneled p = paneled(labeled("circle"));
  const InflationFields fields = inflation_fields(p.triangulation, p.paneling, 1.0);
  const double radius = 200;  // the corpus circle: centre (512, 384), radius 200 px
  double top = 0;
  for (double f : fields.f) top = std::max(top, std::sqrt(f));
  EXPECT_NEAR(top, radius, 0.02 * radius);
  for (std::size_t v = 0; v < fields.s.size(); ++v) {
    if (p.paneling.on_fold[v]) continue;
    EXPECT_NEAR(std::abs(fields.s[v]), 1.0, 1e-6);
    const Eigen::Vector2d x = p.triangulation.points[p.paneling.point[v]] - Eigen::Vector2d(512, -384);
    EXPECT_NEAR(fields.f[v], radius * radius - x.squaredNorm(), 0.03 * radius * radius);
  }
}

// The bean's back lobe: its front sheet meets the front lobe at the hidden fold C -> H from behind
// (it is that fold's back sheet) and folds over at H -> T in front, so its side field turns from
// -1 to +1 across it.
TEST(EnergyInflation, ASheetBetweenAFoldItBacksAndOneItFrontsTurnsSmoothly) {
  const Paneled p = paneled(labeled("bean"));
  const InflationFields fields = inflation_fields(p.triangulation, p.paneling, 1.0);
  double lowest = 1, highest = -1;
  for (std::size_t f = 0; f < p.paneling.triangles.size(); ++f)
    if (p.paneling.triangle_sheet[f] == 2)
      for (int v : p.paneling.triangles[f])
        if (!p.paneling.on_fold[v]) lowest = std::min(lowest, fields.s[v]), highest = std::max(highest, fields.s[v]);
  EXPECT_LT(lowest, -0.5);
  EXPECT_GT(highest, 0.5);
}

TEST(EnergyInflation, StacksStayApart) {
  for (const LabeledDrawing& d : {labeled("bean"), tilted_torus(), labeled("two_blobs")}) {
    const Paneled p = paneled(d);
    const std::vector<double> z =
        inflate_energy(p.triangulation, p.paneling, embed_paneling(p.drawing, p.triangulation, p.paneling));
    EXPECT_EQ(stack_order_violations(p.paneling, z), 0u);
  }
}

}  // namespace
}  // namespace inkshape::core
