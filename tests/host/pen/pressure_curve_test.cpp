#include "inkshape/host/pen/pressure_curve.h"

#include <cmath>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

TEST(PressureCurve, LinearByDefaultAndMonotone) {
  PressureCurve lin;
  EXPECT_TRUE(lin.is_linear());
  EXPECT_DOUBLE_EQ(lin.apply(0.3), 0.3);
  PressureCurve soft{0.0, 0.6, 0.4, 1.0};
  double last = 0;
  for (double p = 0; p <= 1.0; p += 0.01) {
    const double v = soft.apply(p);
    EXPECT_GE(v, last - 1e-12);
    EXPECT_GE(v, p - 1e-9);  // a soft curve lifts light pressure
    last = v;
  }
  EXPECT_NEAR(soft.apply(1.0), 1.0, 1e-9);
  EXPECT_NEAR(soft.apply(0.0), 0.0, 1e-9);
}

// The curve is the cubic Bezier (0,0) (x1,y1) (x2,y2) (1,1): each output is the curve's y where
// its x is the input, checked against points of the curve computed here from its parameter.
TEST(PressureCurve, TheOutputIsOnTheBezierCurve) {
  const PressureCurve c{0.1, 0.5, 0.6, 0.95};
  for (double t = 0.05; t < 1; t += 0.05) {
    const double u = 1 - t;
    const double x = 3 * u * u * t * c.x1 + 3 * u * t * t * c.x2 + t * t * t;
    const double y = 3 * u * u * t * c.y1 + 3 * u * t * t * c.y2 + t * t * t;
    EXPECT_NEAR(c.apply(x), y, 1e-9) << t;
  }
}

TEST(PressureCurve, InputOutsideZeroToOneIsClamped) {
  const PressureCurve c{0.0, 0.6, 0.4, 1.0};
  EXPECT_DOUBLE_EQ(c.apply(-0.5), c.apply(0.0));
  EXPECT_DOUBLE_EQ(c.apply(1.7), c.apply(1.0));
  EXPECT_FALSE(c.is_linear());
}

}  // namespace
}  // namespace inkshape::host
