#include "inkshape/core/inflation.h"

#include <gtest/gtest.h>

#include "blob_fixtures.h"
#include "inkshape/core/errors.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(Inflation, ResamplingKeepsPointsAtLeastTheSpacingApart) {
  std::vector<Eigen::Vector2d> dense;
  for (int i = 0; i <= 1000; ++i) dense.emplace_back(i * 0.1, 0.0);  // 100 units, 0.1 apart
  const auto r = resample_stroke(dense, 1.5);
  for (std::size_t i = 1; i < r.size(); ++i) EXPECT_GE((r[i] - r[i - 1]).norm(), 1.5 - 1e-9);
  EXPECT_NEAR(static_cast<double>(r.size()), 100 / 1.5, 2);
  // A document with only corners is filled in.
  const auto sparse = resample_stroke({{0, 0}, {10, 0}}, 1.0);
  EXPECT_EQ(sparse.size(), 11u);
}

// seed §4.3.1: the width of a disc is its radius, of an ellipse its half minor axis.
TEST(Inflation, WidthMeasure) {
  std::vector<Eigen::Vector2d> disc, ellipse;
  for (int i = 0; i < 200; ++i) {
    const double a = 2 * M_PI * i / 200;
    disc.emplace_back(2 * std::cos(a), 2 * std::sin(a));
    ellipse.emplace_back(3 * std::cos(a), 0.5 * std::sin(a));
  }
  EXPECT_NEAR(contour_width(disc), 2.0, 1e-3);
  EXPECT_NEAR(contour_width(ellipse), 0.5, 1e-3);
  // A right triangle: the axis is the hypotenuse, whose midpoint lies on the contour; the seed's
  // nearest crossing would be 0.
  EXPECT_GT(contour_width({{0, 0}, {4, 0}, {0, 4}}), 0.5);
}

TEST(Inflation, ConstraintsOfTheWidthMethod) {
  const View view{};
  const InflationInput in = prepare_inflation(circle_stroke(512, 384, 170.6667, 200), view, {});
  EXPECT_NEAR(in.width, 1.0, 0.01);
  EXPECT_LT(in.centroid.norm(), 1e-3);
  const auto c = inflation_constraints(in, view, {});
  ASSERT_EQ(c.size(), 2 * in.contour.size() + 2);
  // Zero points on the contour at z = 0, plus points 0.05 outward, and +-1.5 width on the axis.
  for (std::size_t i = 0; i < in.contour.size(); ++i) {
    EXPECT_EQ(c[2 * i].value, 0.0);
    EXPECT_NEAR(c[2 * i].position.z(), 0.0, 1e-12);
    EXPECT_NEAR(c[2 * i + 1].position.head<2>().norm() - c[2 * i].position.head<2>().norm(), 0.05, 1e-3);
  }
  EXPECT_NEAR(std::abs(c[c.size() - 1].position.z()), 1.5 * in.width, 1e-9);
}

TEST(Inflation, ClockwiseStrokesAreTurnedAround) {
  Stroke cw = circle_stroke(512, 384, 100);
  std::reverse(cw.points.begin(), cw.points.end());
  const InflationInput a = prepare_inflation(cw, View{}, {});
  const InflationInput b = prepare_inflation(circle_stroke(512, 384, 100), View{}, {});
  double area_a = 0;
  for (std::size_t i = 0; i < a.contour.size(); ++i) {
    const auto& p = a.contour[i];
    const auto& q = a.contour[(i + 1) % a.contour.size()];
    area_a += p.x() * q.y() - p.y() * q.x();
  }
  EXPECT_GT(area_a, 0.0);
  EXPECT_NEAR(a.width, b.width, 1e-3);
}

}  // namespace
}  // namespace inkshape::core
