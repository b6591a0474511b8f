#include "inkshape/cusp_table/meeting_search.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace inkshape::cusp_table {
namespace {

const WalkField& field() {
  static const WalkField f = [] {
    WalkField w(core::RandomWalkModel{},
                WalkFieldGrid{.x_min = -40, .x_max = 80, .y_max = 50, .theta_bins = 32, .side_steps = 6});
    w.simulate(200000, 3, 2);
    w.prepare();
    return w;
  }();
  return f;
}

// A cusp straight ahead of the tee, heading back at it: without sides the two walks could meet
// above or below the line, mirror images of equal likelihood. The cusp's hidden branch leaves
// toward +y of its heading (pi), i.e. toward -y: the hidden cusp is found there.
TEST(MeetingSearch, HiddenCuspLiesOnTheBranchSide) {
  const double pi = std::numbers::pi;
  const core::HiddenCuspEntry e = find_hidden_cusp(field(), 0.0, pi, 15.0);
  EXPECT_LT(e.y, -0.05);
  EXPECT_TRUE(std::isfinite(e.log_p));
  // Another pair: the hidden cusp lies on the +y side of the cusp's heading line.
  const core::HiddenCuspEntry m = find_hidden_cusp(field(), -0.5, pi + 0.4, 15.0);
  const double nx = -std::sin(pi + 0.4), ny = std::cos(pi + 0.4);  // +y of the cusp's heading
  EXPECT_GT((m.x - std::cos(-0.5)) * nx + (m.y - std::sin(-0.5)) * ny, 0.0);
}

// Every walk passes through its first steps, so the product of densities can peak at an endpoint;
// the hidden cusp keeps min_distance from both.
TEST(MeetingSearch, KeepsAwayFromTheEndpoints) {
  const MeetingSearchOptions o;
  for (double alpha : {-2.0, -1.0, 0.5, 1.5})
    for (double phi : {-2.5, 0.0, 2.0}) {
      const core::HiddenCuspEntry e = find_hidden_cusp(field(), alpha, phi, 15.0, o);
      if (!std::isfinite(e.log_p)) continue;
      EXPECT_GE(std::hypot(e.x, e.y), o.min_distance - 1e-6);
      EXPECT_GE(std::hypot(e.x - std::cos(alpha), e.y - std::sin(alpha)), o.min_distance - 1e-6);
    }
}

}  // namespace
}  // namespace inkshape::cusp_table
