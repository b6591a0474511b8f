#include "inkshape/core/completion/stroke_joins.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

// Points of a circle (centre (500, 400), radius r) from angle a0 to a1, counter-clockwise on screen
// (y down: decreasing angle), about 2 px apart, moved `out` px outward.
std::vector<StrokePoint> arc(double r, double a0, double a1, double out = 0) {
  std::vector<StrokePoint> p;
  const int n = std::max(2, static_cast<int>(std::abs(a1 - a0) * r / 2));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    p.push_back({500 + (r + out) * std::cos(a), 400 - (r + out) * std::sin(a)});
  }
  return p;
}

CleanStroke stroke(std::vector<StrokePoint> p, int source) { return {std::move(p), false, {source}}; }

double degrees(double d) { return d * M_PI / 180; }

TEST(StrokeJoins, ALoopThatStopsShortCloses) {
  // 100 px radius: 5 px short of its start is 2.9 degrees.
  std::vector<CleanStroke> s{stroke(arc(100, 0, degrees(357.1)), 0)};
  const auto joins = join_strokes(s);
  ASSERT_EQ(joins.size(), 1u);
  EXPECT_TRUE(joins[0].closed);
  EXPECT_NEAR(joins[0].gap_px, 5.0, 0.2);
  EXPECT_TRUE(s[0].closed);
}

TEST(StrokeJoins, ALoopThatRunsOnPastItsStartIsCutWhereItCrosses) {
  // From 340 degrees the loop swings 3 px out, then back in across its start at 362 degrees (3.5 px
  // past it), and ends 10 px further on, inside.
  std::vector<StrokePoint> p = arc(100, 0, degrees(340));
  for (double a = 341; a <= 368; a += 1) {
    const double r = a <= 352 ? 100 + 0.25 * (a - 340) : 103 - 0.3 * (a - 352);
    p.push_back({500 + r * std::cos(degrees(a)), 400 - r * std::sin(degrees(a))});
  }
  std::vector<CleanStroke> s{stroke(p, 0)};
  const auto joins = join_strokes(s);
  ASSERT_EQ(joins.size(), 1u);
  EXPECT_TRUE(joins[0].closed);
  EXPECT_EQ(joins[0].gap_px, 0.0);
  EXPECT_GT(joins[0].trimmed_px, 10.0);
  EXPECT_LT(joins[0].trimmed_px, 18.0);
  EXPECT_LT(stroke_length(s[0]), 2 * M_PI * 100 + 4);  // once around: the overlap is gone
}

TEST(StrokeJoins, ALoopThatRunsOnBesideItsStartIsCutBack) {
  // The last 8 px run 3 px outside the start, never crossing it.
  std::vector<StrokePoint> p = arc(100, 0, degrees(354));
  const auto beside = arc(100, degrees(354), degrees(364.6), 3);
  p.insert(p.end(), beside.begin() + 1, beside.end());
  std::vector<CleanStroke> s{stroke(p, 0)};
  const auto joins = join_strokes(s);
  ASSERT_EQ(joins.size(), 1u);
  EXPECT_TRUE(joins[0].closed);
  EXPECT_NEAR(joins[0].trimmed_px, 8.0, 1.5);
}

TEST(StrokeJoins, PiecesOfOneContourJoinInOrderAndTheLoopCloses) {
  std::vector<CleanStroke> s{stroke(arc(100, 0, degrees(118)), 0), stroke(arc(100, degrees(121), degrees(238)), 1),
                             stroke(arc(100, degrees(241), degrees(357)), 2)};
  const auto joins = join_strokes(s);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].closed);
  std::vector<int> order = s[0].sources;  // in drawing order around the loop, from any of them
  std::rotate(order.begin(), std::find(order.begin(), order.end(), 0), order.end());
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(joins.size(), 3u);
  EXPECT_TRUE(joins.back().closed);
}

// A hairpin's ends are close but travel opposite ways: not a loop.
TEST(StrokeJoins, AHairpinStaysOpen) {
  std::vector<StrokePoint> p;
  for (double x = 0; x <= 200; x += 2) p.push_back({300 + x, 300});
  for (double a = 0; a <= M_PI; a += 0.1) p.push_back({500 + 4 * std::sin(a), 304 - 4 * std::cos(a)});
  for (double x = 200; x >= 4; x -= 2) p.push_back({300 + x, 308});
  std::vector<CleanStroke> s{stroke(p, 0)};
  EXPECT_TRUE(join_strokes(s).empty());
  EXPECT_FALSE(s[0].closed);
}

// The bean as some views show it: the stroke leaves its cusp (600, 400), goes round its lobe and
// ends on itself 27 px up from the cusp, 9 px beside its first 14 px, travelling the same way. That
// is a tee on its own contour, not a loop's overlap.
TEST(StrokeJoins, ATeeOnTheStrokesOwnStartStaysOpen) {
  std::vector<StrokePoint> p;
  const std::vector<Eigen::Vector2d> corners{{600, 400}, {600, 340}, {700, 300}, {760, 400},
                                             {700, 470}, {640, 430}, {600, 373}};
  for (std::size_t k = 1; k < corners.size(); ++k)
    for (double u = 0; u < 1; u += 2 / (corners[k] - corners[k - 1]).norm()) {
      const Eigen::Vector2d q = corners[k - 1] + u * (corners[k] - corners[k - 1]);
      p.push_back({q.x(), q.y()});
    }
  p.push_back({600, 373});
  std::vector<CleanStroke> s{stroke(p, 0)};
  EXPECT_TRUE(join_strokes(s).empty());
  EXPECT_FALSE(s[0].closed);
}

TEST(StrokeJoins, StrokesFarApartStayApart) {
  std::vector<CleanStroke> s{stroke(arc(100, 0, degrees(90)), 0), stroke(arc(100, degrees(110), degrees(200)), 1)};
  EXPECT_TRUE(join_strokes(s).empty());
  EXPECT_EQ(s.size(), 2u);
}

}  // namespace
}  // namespace inkshape::core
