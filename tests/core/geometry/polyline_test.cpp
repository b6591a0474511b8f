#include "inkshape/core/geometry/polyline.h"

#include <cmath>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

TEST(Polyline, ResamplingKeepsPointsAtLeastTheSpacingApart) {
  std::vector<Eigen::Vector2d> dense;
  for (int i = 0; i <= 1000; ++i) dense.emplace_back(i * 0.1, 0.0);  // 100 units, 0.1 apart
  const auto r = resample_polyline(dense, 1.5);
  for (std::size_t i = 1; i < r.size(); ++i) EXPECT_GE((r[i] - r[i - 1]).norm(), 1.5 - 1e-9);
  EXPECT_NEAR(static_cast<double>(r.size()), 100 / 1.5, 2);
  // A document with only corners is filled in.
  const auto sparse = resample_polyline({{0, 0}, {10, 0}}, 1.0);
  EXPECT_EQ(sparse.size(), 11u);
}

// seed §4.3.1: the width of a disc is its radius, of an ellipse its half minor axis.
TEST(Polyline, WidthMeasure) {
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

TEST(Polyline, LengthAndSignedArea) {
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(polyline_length(square), 6.0);  // open: three sides
  EXPECT_DOUBLE_EQ(signed_area(square), 4.0);      // counter-clockwise in a y-up frame
  const std::vector<Eigen::Vector2d> clockwise(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(signed_area(clockwise), -4.0);
}

}  // namespace
}  // namespace inkshape::core
