#include "inkshape/core/contour/mass_spring_inflation.h"

#include <gtest/gtest.h>

#include "inkshape/core/contour/embedding.h"
#include "inkshape/core/contour/stack_order.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// At equilibrium the springs balance the pressure: a disc rises to about its radius, front up and
// back down, and its rim stays where the drawing put it.
TEST(MassSpringInflation, ADiscRisesToAboutItsRadius) {
  const Paneled p = paneled(labeled("circle"));
  const std::vector<double> z =
      inflate_mass_spring(p.triangulation, p.paneling, embed_paneling(p.drawing, p.triangulation, p.paneling));
  double top = -1e9, bottom = 1e9;
  for (double v : z) top = std::max(top, v), bottom = std::min(bottom, v);
  EXPECT_NEAR(top, 200, 40);
  EXPECT_NEAR(bottom, -200, 40);
}

TEST(MassSpringInflation, StacksStayApart) {
  for (const LabeledDrawing& d : {labeled("bean"), tilted_torus()}) {
    const Paneled p = paneled(d);
    const std::vector<double> z =
        inflate_mass_spring(p.triangulation, p.paneling, embed_paneling(p.drawing, p.triangulation, p.paneling));
    EXPECT_EQ(stack_order_violations(p.paneling, z), 0u);
  }
}

}  // namespace
}  // namespace inkshape::core
