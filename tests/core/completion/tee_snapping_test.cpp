#include "inkshape/core/completion/tee_snapping.h"

#include <cmath>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

// A straight stroke from a to b, points about 2 px apart.
CleanStroke segment(Eigen::Vector2d a, Eigen::Vector2d b, int source) {
  CleanStroke s;
  const int n = std::max(1, static_cast<int>((b - a).norm() / 2));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(i) / n);
    s.points.push_back({q.x(), q.y()});
  }
  s.sources = {source};
  return s;
}

// A horizontal crossbar at y = 300 and a stem coming down to it at `angle` degrees from it, ending
// `miss` px along its direction from the bar (negative: past it).
std::vector<CleanStroke> tee(double angle, double miss) {
  const double a = angle * M_PI / 180;
  const Eigen::Vector2d d(std::cos(a), std::sin(a));  // down and to the right
  const Eigen::Vector2d hit(500, 300), end = hit - miss * d;
  return {segment({300, 300}, {700, 300}, 0), segment(end - 150 * d, end, 1)};
}

TEST(TeeSnapping, AnEndThatRanPastTheContourIsCutBackOntoIt) {
  for (double angle : {90.0, 50.0, 25.0}) {
    SCOPED_TRACE(angle);
    auto s = tee(angle, -4);
    const auto snaps = snap_tee_ends(s);
    ASSERT_EQ(snaps.size(), 1u);
    EXPECT_NEAR(snaps[0].trimmed_px, 4.0, 1e-6);
    EXPECT_NEAR(s[1].points.back().y, 300.0, 1e-9);
    EXPECT_NEAR(s[1].points.back().x, 500.0, 1e-6);
  }
}

TEST(TeeSnapping, AnEndThatStoppedShortIsExtendedOntoTheContour) {
  for (double angle : {90.0, 50.0, 25.0}) {
    SCOPED_TRACE(angle);
    auto s = tee(angle, 4);
    const auto snaps = snap_tee_ends(s);
    ASSERT_EQ(snaps.size(), 1u);
    EXPECT_NEAR(snaps[0].extended_px, 4.0, 1e-6);
    EXPECT_NEAR(s[1].points.back().y, 300.0, 1e-9);
  }
}

TEST(TeeSnapping, EndsOnTheContourOrFarFromItAreLeftAlone) {
  auto on = tee(70, 0);
  EXPECT_TRUE(snap_tee_ends(on).empty());
  auto far = tee(70, 20);  // a cusp 20 px short of the bar
  const auto before = far[1].points;
  EXPECT_TRUE(snap_tee_ends(far).empty());
  EXPECT_EQ(far[1].points, before);
}

// The stroke's own contour counts, away from the end itself: a stem curling back onto its stroke.
TEST(TeeSnapping, AnEndSnapsOntoItsOwnStrokeFarAlongIt) {
  CleanStroke s = segment({300, 300}, {600, 300}, 0);
  for (double y = 302; y <= 400; y += 2) s.points.push_back({600, y});
  for (double x = 598; x >= 450; x -= 2) s.points.push_back({x, 400});
  for (double y = 398; y >= 304; y -= 2) s.points.push_back({450, y});  // up to 4 px short of y = 300
  std::vector<CleanStroke> strokes{s};
  const auto snaps = snap_tee_ends(strokes);
  ASSERT_EQ(snaps.size(), 1u);
  EXPECT_FALSE(snaps[0].at_start);
  EXPECT_NEAR(strokes[0].points.back().y, 300.0, 1e-9);
}

}  // namespace
}  // namespace inkshape::core
