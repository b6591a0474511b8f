#include "inkshape/core/curves/redraw_confidence.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/curves/redraw.h"

#include "curve_fixtures.h"
#include "hand_drawn.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The expected error falls as the view turns away (the lines cross the stroke less glancingly and
// the view sees more of each unit of depth), and is infinite from the view the curve was drawn in.
TEST(RedrawConfidence, TheExpectedErrorFallsAsTheViewTurns) {
  const std::vector<Eigen::Vector3d> curve = on_view_plane(drawn(sampled(cord, 200), camera(0)), camera(0));
  EXPECT_FALSE(std::isfinite(expected_redraw_error(curve, camera(0), camera(0))));
  double last = INFINITY;
  for (double yaw : {5.0, 10.0, 20.0, 40.0, 80.0}) {
    const double e = expected_redraw_error(curve, camera(0), camera(yaw));
    EXPECT_LT(e, last) << yaw;
    last = e;
  }
}

// It predicts the worst of ten hands' redraws of the cord, the bump and the wave from 10 to 40
// degrees within a factor of three (measured: docs/curves.md §3d).
TEST(RedrawConfidence, ItPredictsWhatAHandsRedrawComesTo) {
  for (auto f : {cord, bump, wave}) {
    const std::vector<Eigen::Vector3d> truth = sampled(f, 200);
    const std::vector<Eigen::Vector3d> curve = on_view_plane(drawn(truth, camera(0)), camera(0));
    for (double yaw : {10.0, 20.0, 40.0}) {
      double worst = 0;
      for (std::uint32_t seed = 1; seed <= 10; ++seed) {
        const RedrawnCurve r =
            redraw_curve(curve, camera(0), camera(yaw), test_hand::hand_redrawn(drawn(truth, camera(yaw)), seed));
        worst = std::max(worst, mean_distance_to(r.points, truth) / length(truth));
      }
      const double expected = expected_redraw_error(curve, camera(0), camera(yaw));
      EXPECT_LT(worst, expected) << yaw;
      EXPECT_GT(worst, expected / 3) << yaw;
    }
  }
}

}  // namespace
}  // namespace inkshape::core
