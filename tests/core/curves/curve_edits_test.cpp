#include "inkshape/core/curves/curve_edits.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "inkshape/core/curves/epipolar_lines.h"
#include "inkshape/core/sketch/errors.h"

#include "curve_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

double moved_in(const Camera& c, const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, (c.project(a[i]) - c.project(b[i])).head<2>().norm());
  return worst;
}

// seed §5.1.2: points moved along the epipolar lines keep their place in the view the curve was
// drawn in; the dragged one goes where the current view puts it.
TEST(CurveEdits, PointsAndStrokesMoveAlongTheirEpipolarLines) {
  for (Projection p : {Projection::orthographic, Projection::perspective}) {
    const Camera drawn_in = camera(0, 0, p), now = camera(70, 10, p);
    const std::vector<Eigen::Vector3d> curve = on_view_plane(drawn(sampled(cord, 40), drawn_in), drawn_in);
    // A drag to a point of the line, and one off it (the point goes to the nearest of its line).
    const Eigen::Vector2d to = now.project(curve[12] + 0.5 * drawn_in.sight_line(curve[12]).direction).head<2>();
    const std::vector<Eigen::Vector3d> segment = move_along_sight_lines(curve, drawn_in, now, 10, 15, 12, to);
    EXPECT_LT(moved_in(drawn_in, curve, segment), 1e-6);
    EXPECT_LT((now.project(segment[12]).head<2>() - to).norm(), 1e-6);
    const Eigen::Vector2d off = to + 20 * epipolar_lines({curve[12]}, drawn_in, now)[0].direction.unitOrthogonal();
    const auto nearest = move_along_sight_lines(curve, drawn_in, now, 12, 12, 12, off);
    EXPECT_LT((now.project(nearest[12]).head<2>() - to).norm(), p == Projection::orthographic ? 1e-6 : 2.0);
    for (std::size_t i = 0; i < curve.size(); ++i) {
      if (i < 10 || i > 15) {
        EXPECT_EQ(segment[i], curve[i]);
      }
    }
    const std::vector<Eigen::Vector3d> whole = move_along_sight_lines(curve, drawn_in, now, 0, 40, 20, to);
    EXPECT_LT(moved_in(drawn_in, curve, whole), 1e-6);
    EXPECT_GT((whole[0] - curve[0]).norm(), 0.01);
  }
}

// The shear: the ends stay, the dragged point follows, and every point lands on the plane through
// the ends and the dragged point, on its own sight line.
TEST(CurveEdits, AShearKeepsTheEndsAndPutsEveryPointOnOnePlane) {
  const Camera drawn_in = camera(0), now = camera(80, 15);
  const std::vector<Eigen::Vector3d> curve = on_view_plane(drawn(sampled(cord, 40), drawn_in), drawn_in);
  // Point 13 (not the middle one: the cord's middle lies on the line through its ends).
  const Eigen::Vector2d to = now.project(curve[12] + 0.8 * drawn_in.sight_line(curve[12]).direction).head<2>();
  const std::vector<Eigen::Vector3d> s = shear_curve(curve, drawn_in, now, 12, to);
  EXPECT_EQ(s.front(), curve.front());
  EXPECT_EQ(s.back(), curve.back());
  EXPECT_LT(moved_in(drawn_in, curve, s), 1e-6);
  EXPECT_LT((now.project(s[12]).head<2>() - to).norm(), 1e-6);
  const Eigen::Vector3d n = (s.back() - s.front()).cross(s[12] - s.front()).normalized();
  for (const Eigen::Vector3d& q : s) EXPECT_NEAR((q - s.front()).dot(n), 0, 1e-9);
  EXPECT_GT((s[30] - curve[30]).norm(), 0.05);  // the others follow the plane
}

TEST(CurveEdits, EndsOutsidePointsAndFlatShearsAreRefused) {
  const Camera drawn_in = camera(0), now = camera(80);
  const std::vector<Eigen::Vector3d> line = on_view_plane({{300, 384}, {400, 384}, {500, 384}}, drawn_in);
  const Eigen::Vector2d here = now.project(line[1]).head<2>();
  EXPECT_THAT([&] { (void)shear_curve(line, drawn_in, now, 0, here); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("ends stay")));
  EXPECT_THAT([&] { (void)shear_curve(line, drawn_in, now, 1, here); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("in line with the ends")));
  EXPECT_THAT([&] { (void)move_along_sight_lines(line, drawn_in, now, 0, 5, 1, here); },
              testing::ThrowsMessage<InvalidInput>(testing::HasSubstr("has no point 6")));
  EXPECT_THROW((void)move_along_sight_lines(line, drawn_in, drawn_in, 0, 2, 1, here), InvalidInput);  // the same view
}

}  // namespace
}  // namespace inkshape::core
