#include "inkshape/core/completion/stroke_cleanup.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"
#include "hand_drawn.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(StrokeCleanup, NonFiniteAndDegenerateStrokesAreNamed) {
  Sketch s;
  s.strokes = {circle_stroke(500, 400, 100)};
  s.strokes[0].points[7].y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT([&] { clean_contour_strokes(s); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("strokes[0]: point 7 is not a finite number")));
  s.strokes = {circle_stroke(500, 400, 100), line_stroke({{10, 10}, {10, 10}})};
  EXPECT_THAT([&] { clean_contour_strokes(s); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("strokes[1]: fewer than 2 distinct points")));
}

TEST(StrokeCleanup, ADrawingTooLongToCompleteIsRefused) {
  Sketch s;
  s.strokes = {line_stroke({{0, 0}, {100000, 0}, {100000, 1}, {0, 1}, {0, 2}, {100000, 2}})};
  EXPECT_THAT([&] { clean_contour_strokes(s); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("px long; at most 200000 px")));
}

// A loop in three pieces, the last overlapping the first: one closed stroke made of all three,
// and the line says what happened, naming the strokes as drawn.
TEST(StrokeCleanup, PiecesOfALoopBecomeOneClosedStroke) {
  Sketch s;
  for (auto [from, to] : {std::pair{0, 118}, {121, 238}, {241, 363}}) {  // gaps of 6 px, 6 px overlap
    Stroke piece;
    for (int i = from; i <= to; ++i) {
      const double a = -2 * M_PI * i / 360;  // counter-clockwise on screen
      piece.points.push_back({500 + 120 * std::cos(a), 400 + 120 * std::sin(a)});
    }
    s.strokes.push_back(piece);
  }
  const StrokeCleanup c = clean_contour_strokes(s);
  ASSERT_EQ(c.sketch.strokes.size(), 1u);
  std::vector<int> order = c.sources[0];  // in drawing order around the loop, from any of them
  std::rotate(order.begin(), std::find(order.begin(), order.end(), 0), order.end());
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
  const auto& p = c.sketch.strokes[0].points;
  EXPECT_EQ(p.front(), p.back());
  EXPECT_TRUE(c.changed());
  EXPECT_EQ(c.joins.size(), 3u);
  EXPECT_THAT(describe(c), testing::MatchesRegex("stroke . continues stroke .; strokes? .* continues strokes? .*; "
                                                 "closed strokes .\\+.\\+."));
}

// An exact drawing keeps its structure: the bean's one stroke, its tee snapped (it ends a fraction
// of a pixel off the contour), its points within half a pixel of the stroke as drawn.
TEST(StrokeCleanup, AnExactDrawingKeepsItsShape) {
  const Sketch bean = sketch("bean");
  const StrokeCleanup c = clean_contour_strokes(bean);
  ASSERT_EQ(c.sketch.strokes.size(), 1u);
  EXPECT_TRUE(c.joins.empty());
  const std::vector<Eigen::Vector2d> drawn = test_hand::positions(bean.strokes[0]);
  for (const StrokePoint& q : c.sketch.strokes[0].points)
    EXPECT_LT(test_hand::distance_to_polyline(position(q), drawn, 0, 0), 0.5);
}

TEST(StrokeCleanup, DisabledItOnlyChecksTheStrokes) {
  const Sketch hand = test_hand::hand_drawn(sketch("circle"), 3);
  StrokeCleanupOptions o;
  o.enabled = false;
  const StrokeCleanup c = clean_contour_strokes(hand, o);
  ASSERT_EQ(c.sketch.strokes.size(), hand.strokes.size());
  EXPECT_FALSE(c.changed());
  EXPECT_EQ(describe(c), "");
}

// Every hand-drawn circle (a loop that misses or overlaps, in pieces or not) is one closed stroke.
TEST(StrokeCleanup, EveryHandDrawnCircleCloses) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    const StrokeCleanup c = clean_contour_strokes(test_hand::hand_drawn(sketch("circle"), seed));
    ASSERT_EQ(c.sketch.strokes.size(), 1u);
    EXPECT_EQ(c.sketch.strokes[0].points.front(), c.sketch.strokes[0].points.back());
  }
}

}  // namespace
}  // namespace inkshape::core
