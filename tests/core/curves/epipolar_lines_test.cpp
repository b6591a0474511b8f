#include "inkshape/core/curves/epipolar_lines.h"

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "curve_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

double off_line(const EpipolarLine& l, const Eigen::Vector2d& q) {
  const Eigen::Vector2d r = q - l.point;
  return std::abs(l.direction.x() * r.y() - l.direction.y() * r.x());
}

// seed §5.1.1: a point moved along the previous view's sight line stays put there and runs along
// its epipolar line in the current view; sight_line_parameter finds how far it went.
TEST(EpipolarLines, APointMovedAlongItsSightLineStaysOnItsLine) {
  const std::vector<Eigen::Vector3d> curve = sampled(cord, 20);
  for (Projection p : {Projection::orthographic, Projection::perspective}) {
    const Camera previous = camera(0, 0, p), current = camera(70, -20, p);
    const std::vector<EpipolarLine> lines = epipolar_lines(curve, previous, current);
    ASSERT_EQ(lines.size(), curve.size());
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const Ray sight = previous.sight_line(curve[i]);
      for (double t : {-1.3, 0.4, 2.0}) {
        const Eigen::Vector3d moved = curve[i] + t * sight.direction;
        EXPECT_LT((previous.project(moved).head<2>() - previous.project(curve[i]).head<2>()).norm(), 1e-9);
        const Eigen::Vector2d seen = current.project(moved).head<2>();
        EXPECT_LT(off_line(lines[i], seen), 1e-7);
        EXPECT_NEAR(sight_line_parameter(curve[i], previous, current, seen), t, 1e-9);
      }
    }
  }
}

// With perspective views every epipolar line passes through the epipole: the previous eye as the
// current view sees it (Figure 5.1).
TEST(EpipolarLines, PerspectiveLinesMeetAtTheEpipole) {
  const Camera previous = camera(0, 0, Projection::perspective), current = camera(50, 10, Projection::perspective);
  const Eigen::Vector2d epipole = current.project(previous.eye()).head<2>();
  for (const EpipolarLine& l : epipolar_lines(sampled(helix, 30), previous, current))
    EXPECT_LT(off_line(l, epipole), 1e-6);
}

TEST(EpipolarLines, AViewAlongThePreviousSightLinesIsRefused) {
  EXPECT_THROW((void)epipolar_lines(sampled(cord, 5), camera(0), camera(0)), InvalidInput);
  EXPECT_THROW((void)epipolar_lines(sampled(cord, 5), camera(30), camera(210)), InvalidInput);  // looking back
}

}  // namespace
}  // namespace inkshape::core
