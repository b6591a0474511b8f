#include "inkshape/core/geometry/bezier.h"

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

TEST(Bezier, EndsAndMidpointOfACubic) {
  const CubicBezier c{{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 2), Eigen::Vector2d(4, 0)}};
  EXPECT_TRUE(c.at(0).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(c.at(1).isApprox(Eigen::Vector2d(4, 0)));
  // B(1/2) = (p0 + 3 p1 + 3 p2 + p3) / 8.
  EXPECT_TRUE(c.at(0.5).isApprox(Eigen::Vector2d(2, 1.5)));
}

TEST(Bezier, SampleGivesNPlusOnePointsWithBothEnds) {
  const CubicBezier line{{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0), Eigen::Vector2d(3, 0)}};
  const auto pts = line.sample(6);
  ASSERT_EQ(pts.size(), 7u);
  EXPECT_TRUE(pts.front().isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(pts.back().isApprox(Eigen::Vector2d(3, 0)));
  // Evenly spaced handles: uniform parameter steps are uniform in length.
  for (std::size_t i = 1; i < pts.size(); ++i) EXPECT_NEAR(pts[i].x() - pts[i - 1].x(), 0.5, 1e-12);
}

}  // namespace
}  // namespace inkshape::core
