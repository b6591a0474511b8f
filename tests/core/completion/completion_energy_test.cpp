#include "inkshape/core/completion/completion_energy.h"

#include <cmath>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

using V = Eigen::Vector2d;

// Figure 3.11: the handles lie a third of the way, along the endpoints' directions.
TEST(CompletionEnergy, BezierHandlesAtAThird) {
  const CubicBezier c = completion_curve({0, 0}, {1, 0}, {300, 0}, {0, 1});
  EXPECT_EQ(c.p[0], V(0, 0));
  EXPECT_NEAR((c.p[1] - V(100, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.p[2] - V(300, 100)).norm(), 0.0, 1e-12);
  EXPECT_EQ(c.at(1.0), V(300, 0));
  EXPECT_EQ(c.sample(16).size(), 17u);
}

// Two endpoints facing each other on a line: a straight completion costs nothing.
TEST(CompletionEnergy, StraightContinuationIsFree) {
  EXPECT_NEAR(completion_energy({0, 0}, {1, 0}, {200, 0}, {-1, 0}), 0.0, 1e-12);
}

TEST(CompletionEnergy, BendingAndLengthCost) {
  const double bend = completion_energy({0, 0}, {1, 0}, {200, 200}, {0, -1});  // a quarter turn
  const double straight = completion_energy({0, 0}, {1, 0}, {200, 0}, {-1, 0});
  EXPECT_GT(bend, straight);
  // The same shape twice as large: the turning is the same, the length term grows (e^l).
  const double big = completion_energy({0, 0}, {1, 0}, {400, 400}, {0, -1});
  EXPECT_GT(big, bend);
  const double ratio = (big - endpoint_energy({1, 0}, {0, -1})) / (bend - endpoint_energy({1, 0}, {0, -1}));
  const CompletionEnergyOptions o;
  double len = 0;
  const auto pts = completion_curve({0, 0}, {1, 0}, {200, 200}, {0, -1}).sample(o.samples);
  for (std::size_t i = 1; i < pts.size(); ++i) len += (pts[i] - pts[i - 1]).norm();
  EXPECT_NEAR(ratio, std::exp(len / (o.canvas_width_px / 6.0)), 1e-9);  // lengths in world units
  // Symmetric in the two endpoints.
  EXPECT_NEAR(completion_energy({200, 200}, {0, -1}, {0, 0}, {1, 0}), bend, 1e-9);
}

// The seed's piecewise endpoint term, continuous at epsilon2.
TEST(CompletionEnergy, EndpointTerm) {
  const CompletionEnergyOptions o;
  auto at_angle = [&](double a) { return endpoint_energy({1, 0}, V(-std::cos(a), -std::sin(a)), o); };
  EXPECT_EQ(at_angle(0.1), 0.0);
  EXPECT_EQ(at_angle(1.0), 1.0);
  EXPECT_NEAR(at_angle(o.epsilon2 + 1e-9), 1.0, 1e-6);
  EXPECT_NEAR(at_angle(3.0), std::exp(3.0 - o.epsilon2), 1e-9);
}

}  // namespace
}  // namespace inkshape::core
