#include "inkshape/core/contour/mass_spring_inflation.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/contour/embedding.h"
#include "inkshape/core/contour/stack_order.h"
#include "inkshape/core/sketch/errors.h"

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

// A thin torus nearly edge-on: three contour points almost in a line made a planar angle of
// 1e-14 rad, a cotangent weight of 3.7e14 whose rows no longer summed to zero, and the relaxation
// grew to 1e60 px (docs/contour_surfaces.md §5). Capped, it stays as deep as the drawing is wide.
TEST(MassSpringInflation, ANearlyFlatTriangleDoesNotMakeTheRelaxationDiverge) {
  using namespace test_oracle;
  FiguralCompletionOptions as_drawn;
  as_drawn.cleanup.enabled = false;
  const Sketch s = visible_contours({transformed(torus(1.0, 0.2), rotation_x(73), {0, 0, 0})}).sketch;
  const Paneled p = paneled(complete_figure(s, as_drawn).configurations.at(0).drawing);
  const std::vector<double> z =
      inflate_mass_spring(p.triangulation, p.paneling, embed_paneling(p.drawing, p.triangulation, p.paneling));
  double deepest = 0;
  for (double v : z) deepest = std::max(deepest, std::abs(v));
  EXPECT_LT(deepest, 200);  // the tube is 34 px wide on the canvas
  EXPECT_EQ(stack_order_violations(p.paneling, z), 0u);
}

// A relaxation that runs away is an error, not a surface.
TEST(MassSpringInflation, ADivergedRelaxationIsAnError) {
  const Paneled p = paneled(labeled("circle"));
  MassSpringInflationOptions o;
  o.pressure = std::nan("");
  EXPECT_THAT([&] { inflate_mass_spring(p.triangulation, p.paneling, embed_paneling(p.drawing, p.triangulation, p.paneling), o); },
              testing::ThrowsMessage<NumericalFailure>(testing::HasSubstr("the relaxation diverged")));
}

}  // namespace
}  // namespace inkshape::core
