#include "inkshape/core/curves/redraw_alignment.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "curve_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

struct Drawn {
  std::vector<EpipolarLine> lines;
  std::vector<Eigen::Vector2d> stroke;  // the exact redraw
};

// A curve drawn flat in the front view and its true shape seen from `second`.
Drawn drawn_from(Eigen::Vector3d (*f)(double), const Camera& second) {
  const std::vector<Eigen::Vector3d> truth = sampled(f, 200);
  const Camera first = camera(0);
  const std::vector<Eigen::Vector3d> curve = on_view_plane(drawn(truth, first), first);
  return {epipolar_lines(curve, first, second), drawn(truth, second)};
}

// An exact redraw is left as it is.
TEST(RedrawAlignment, AnExactRedrawIsLeftAlone) {
  for (auto f : {cord, bump, helix}) {
    const Drawn d = drawn_from(f, camera(60));
    const RedrawAlignment a = align_redraw(d.lines, d.stroke);
    EXPECT_FALSE(a.reversed);
    EXPECT_NEAR(a.scale, 1.0, 1e-3);
    EXPECT_LT(a.shift.norm(), 0.05);
  }
}

// A redraw 4 % too large about its middle and 3 px off is put back on its lines.
TEST(RedrawAlignment, ARedrawTooLargeAndOffItsLinesIsPutBack) {
  for (auto f : {cord, bump}) {
    const Drawn d = drawn_from(f, camera(60));
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (const auto& q : d.stroke) m += q / static_cast<double>(d.stroke.size());
    std::vector<Eigen::Vector2d> off;
    for (const auto& q : d.stroke) off.push_back(m + 1.04 * (q - m) + Eigen::Vector2d(0, 3));
    const RedrawAlignment a = align_redraw(d.lines, off);
    for (std::size_t k = 0; k < off.size(); k += 20) EXPECT_LT((a.stroke[k] - d.stroke[k]).norm(), 1.0) << k;
    EXPECT_NEAR(a.scale, 1 / 1.04, 0.005);
  }
}

// The direction comes from the ends: across their lines when that tells (the cord's ends are at
// different heights), along them when not (the bump's both ends are at one height), and the way
// the curve was drawn when nothing tells (both ends at one point).
TEST(RedrawAlignment, TheDirectionComesFromTheEnds) {
  for (auto f : {cord, bump}) {
    const Drawn d = drawn_from(f, camera(60));
    std::vector<Eigen::Vector2d> back = d.stroke;
    std::reverse(back.begin(), back.end());
    EXPECT_FALSE(align_redraw(d.lines, d.stroke).reversed);
    const RedrawAlignment a = align_redraw(d.lines, back);
    EXPECT_TRUE(a.reversed);
    EXPECT_LT((a.stroke.front() - d.stroke.front()).norm(), 0.05);  // in the curve's direction again
  }
  const Drawn end_on = drawn_from(wave, camera(90));
  ASSERT_LT((end_on.stroke.front() - end_on.stroke.back()).norm(), 1.0);
  std::vector<Eigen::Vector2d> back = end_on.stroke;
  std::reverse(back.begin(), back.end());
  EXPECT_FALSE(align_redraw(end_on.lines, back).reversed);
}

}  // namespace
}  // namespace inkshape::core
