#include "inkshape/core/curves/redraw.h"

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "curve_fixtures.h"
#include "hand_drawn.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

struct Recovery {
  double error = 0;          // mean point distance over the curve's length
  double first_view_px = 0;  // how far the curve moved in the view it was first drawn in
  std::size_t matched = 0;
};

/// A known curve drawn in `first`, redrawn in `second` (both strokes its exact projections, rounded
/// to the pixel as a tablet reports them when `pixel` is set).
Recovery recover(const std::vector<Eigen::Vector3d>& truth, const Camera& first, const Camera& second,
                 RedrawMatching matching = RedrawMatching::monotone, bool pixel = false) {
  auto stroke_in = [&](const Camera& c) {
    std::vector<Eigen::Vector2d> s = drawn(truth, c);
    if (pixel)
      for (auto& q : s) q = q.array().round();
    return s;
  };
  const std::vector<Eigen::Vector3d> curve = on_view_plane(stroke_in(first), first);
  RedrawOptions o;
  o.matching = matching;
  const RedrawnCurve r = redraw_curve(curve, first, second, stroke_in(second), o);
  Recovery out{mean_distance(r.points, truth) / length(truth), 0, r.matched_count};
  for (std::size_t i = 0; i < curve.size(); ++i)
    out.first_view_px =
        std::max(out.first_view_px, (first.project(r.points[i]) - first.project(curve[i])).head<2>().norm());
  return out;
}

// seed §5.1.2: a helix and a cord with a bump (Figure 5.5), drawn in one view and redrawn from
// another about 90 degrees away, come back within 1 % of their length, and the first view still
// sees them where they were drawn.
TEST(Redraw, RecoversKnownCurvesFromTwoViews) {
  using CurveFn = Eigen::Vector3d (*)(double);
  for (const auto& [name, f] :
       {std::pair<const char*, CurveFn>{"helix", helix}, std::pair<const char*, CurveFn>{"cord", cord}}) {
    const std::vector<Eigen::Vector3d> truth = sampled(f, 200);
    for (Projection p : {Projection::orthographic, Projection::perspective}) {
      for (RedrawMatching m : {RedrawMatching::seed, RedrawMatching::monotone}) {
        const Recovery r = recover(truth, camera(0, 0, p), camera(90, 15, p), m, true);
        SCOPED_TRACE(std::string(name) + (p == Projection::perspective ? " perspective" : " orthographic") +
                     (m == RedrawMatching::seed ? " seed" : " monotone"));
        // The seed's matching is only measured: on the cord, whose lines are not in the curve's
        // order across the stroke, its forward search jumps ahead (about a tenth of the points match).
        if (m == RedrawMatching::monotone) {
          EXPECT_LT(r.error, 0.01);
        }
        EXPECT_LT(r.first_view_px, 0.5);
        std::printf("%s %s %s: error %.4f%% of the length, %zu of %zu matched\n", name,
                    p == Projection::perspective ? "perspective" : "orthographic",
                    m == RedrawMatching::seed ? "seed" : "monotone", 100 * r.error, r.matched, truth.size());
      }
    }
  }
}

// Views 30 and 150 degrees apart: the epipolar lines cross the stroke at a glancing angle, so a
// pixel of the stroke becomes more depth; the method degrades as the views get closer together or
// nearer to opposite (measured figures printed).
TEST(Redraw, DegradesGracefullyAsTheViewsComeTogether) {
  const std::vector<Eigen::Vector3d> truth = sampled(cord, 200);
  for (double angle : {30.0, 60.0, 90.0, 120.0, 150.0}) {
    const Recovery r = recover(truth, camera(0), camera(angle), RedrawMatching::monotone, true);
    std::printf("cord, views %.0f degrees apart: error %.3f%% of the length\n", angle, 100 * r.error);
    EXPECT_LT(r.error, 0.03) << angle;
    EXPECT_LT(r.first_view_px, 0.5) << angle;
  }
}

// Figure 5.7: a flat spiral drawn from above, redrawn from the side to give it height. Every
// epipolar line (vertical in the side view) crosses the side view's zigzag several times.
TEST(Redraw, TheSpiralOfFigureFiveSevenMatchesMonotonically) {
  auto spiral = [](double u) {
    const double t = 6 * M_PI * u, r = 0.3 + 0.8 * u;
    return Eigen::Vector3d(r * std::cos(t), -1 + 2 * u, r * std::sin(t));
  };
  const std::vector<Eigen::Vector3d> truth = sampled(spiral, 240);
  const Camera top = camera(0, 90), side = camera(0, 0);
  const Recovery seed = recover(truth, top, side, RedrawMatching::seed, true);
  const Recovery monotone = recover(truth, top, side, RedrawMatching::monotone, true);
  std::printf("spiral: seed matching error %.2f%% (%zu matched), monotone %.2f%% (%zu matched)\n", 100 * seed.error,
              seed.matched, 100 * monotone.error, monotone.matched);
  EXPECT_LT(monotone.error, 0.01);
  EXPECT_GT(seed.error, 5 * monotone.error);  // the case the seed's matching fails
}

// The stroke may be drawn from the curve's end back to its start.
TEST(Redraw, AStrokeDrawnBackwardsMatchesTheSamePoints) {
  const std::vector<Eigen::Vector3d> truth = sampled(cord, 120);
  const Camera first = camera(0), second = camera(80, 10);
  const std::vector<Eigen::Vector3d> curve = on_view_plane(drawn(truth, first), first);
  std::vector<Eigen::Vector2d> back = drawn(truth, second);
  std::reverse(back.begin(), back.end());
  const RedrawnCurve r = redraw_curve(curve, first, second, back);
  EXPECT_LT(mean_distance(r.points, truth) / length(truth), 0.01);
}

TEST(Redraw, AStrokeThatCrossesNoLineIsRefused) {
  const std::vector<Eigen::Vector3d> curve = on_view_plane(drawn(sampled(cord, 50), camera(0)), camera(0));
  // From the side the lines are horizontal, through the curve's heights; a stroke along the top.
  EXPECT_THROW((void)redraw_curve(curve, camera(0), camera(90), {{5, 5}, {1000, 5}}), InvalidInput);
  EXPECT_THROW((void)redraw_curve(curve, camera(0), camera(90), {{5, 100}}), InvalidInput);
}

// Redraws as people make them (tests/core/hand_drawn.h): the first drawing and the redraw both by
// hand, the redraw 3-5 % too large or small and a few pixels off its lines, from 30 to 150 degrees
// away, with and without perspective, drawn either way along the curve. Curves whose halves look
// alike along the lines (the bump, the wave) tempted the matching to run the stroke backwards.
// Exact redraws come back within 1 % of the curve's length, hand-drawn ones within 2 %, and none is
// read backwards, save where nothing can tell (the curve's two ends at one point of the view: the
// bump and the wave seen end-on from exactly 90 degrees, drawn backwards).
TEST(Redraw, HandDrawnInconsistentRedrawsComeBackAndNeverReverse) {
  using CurveFn = Eigen::Vector3d (*)(double);
  int checked = 0;
  for (const auto& [name, f] : {std::pair<const char*, CurveFn>{"cord", cord}, {"bump", bump}, {"wave", wave},
                                {"helix", helix}}) {
    const std::vector<Eigen::Vector3d> truth = sampled(f, 200);
    for (double angle : {30.0, 60.0, 90.0, 120.0, 150.0})
      for (Projection p : {Projection::orthographic, Projection::perspective})
        for (std::uint32_t seed = 0; seed <= 5; ++seed)
          for (bool backwards : {false, true}) {
            SCOPED_TRACE(std::string(name) + " " + std::to_string(angle) + (p == Projection::perspective ? " persp" : "") +
                         " seed " + std::to_string(seed) + (backwards ? " backwards" : ""));
            const Camera first = camera(0, 0, p), second = camera(angle, seed % 2 ? 15 : 0, p);
            std::vector<Eigen::Vector2d> a = drawn(truth, first), b = drawn(truth, second);
            if (seed > 0) a = test_hand::hand_drawn_line(a, seed), b = test_hand::hand_redrawn(b, seed);
            if (backwards) std::reverse(b.begin(), b.end());
            const RedrawnCurve r = redraw_curve(on_view_plane(a, first), first, second, b);
            const bool ends_meet = (second.project(truth.front()) - second.project(truth.back())).head<2>().norm() < 10;
            if (ends_meet && backwards) continue;  // read as drawn the curve's way: the mirror image
            EXPECT_EQ(r.reversed, backwards);
            EXPECT_LT(mean_distance_to(r.points, truth) / length(truth), seed > 0 ? 0.02 : 0.01);
            ++checked;
          }
  }
  EXPECT_GT(checked, 450);
}

}  // namespace
}  // namespace inkshape::core
