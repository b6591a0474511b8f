#include "inkshape/core/completion/clean_stroke.h"

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

std::vector<StrokePoint> line(std::initializer_list<std::pair<double, double>> xy) {
  std::vector<StrokePoint> p;
  for (auto [x, y] : xy) p.push_back({x, y});
  return p;
}

TEST(CleanStroke, LerpCarriesPressureAndTime) {
  const StrokePoint m = lerp({0, 0, 0.2, 1.0}, {10, 20, 0.6, 2.0}, 0.25);
  EXPECT_DOUBLE_EQ(m.x, 2.5);
  EXPECT_DOUBLE_EQ(m.y, 5.0);
  EXPECT_DOUBLE_EQ(m.pressure, 0.3);
  EXPECT_DOUBLE_EQ(m.t, 1.25);
}

TEST(CleanStroke, AClosedStrokeCountsItsClosingSegment) {
  CleanStroke s{line({{0, 0}, {10, 0}, {10, 10}, {0, 10}}), false, {0}};
  EXPECT_DOUBLE_EQ(stroke_length(s), 30.0);
  s.closed = true;
  EXPECT_DOUBLE_EQ(stroke_length(s), 40.0);
}

// The chord, not the last segment: a 1 px hook at the end does not turn the direction.
TEST(CleanStroke, TravelDirectionIgnoresAHookAtTheEnd) {
  const auto p = line({{0, 0}, {5, 0}, {10, 0}, {15, 0}, {20, 0}, {20.5, 1.0}});
  const Eigen::Vector2d end = travel_direction(p, false, 10);
  EXPECT_GT(end.x(), 0.99);
  const Eigen::Vector2d start = travel_direction(p, true, 10);
  EXPECT_NEAR(start.x(), 1.0, 1e-12);
}

TEST(CleanStroke, EndWindowsRunInwardUntilTheirArcIsCovered) {
  const auto p = line({{0, 0}, {4, 0}, {8, 0}, {12, 0}, {16, 0}, {20, 0}});
  EXPECT_EQ(end_window(p, true, 6), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(end_window(p, false, 6), (std::vector<std::size_t>{5, 4, 3}));
  EXPECT_EQ(end_window(p, false, 100).size(), p.size());
}

}  // namespace
}  // namespace inkshape::core
