#include "inkshape/core/blobs/inflation.h"

#include <limits>
#include <utility>

#include <gtest/gtest.h>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/geometry/silhouette.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(Inflation, ConstraintsOfTheWidthMethod) {
  const View view{};
  const InflationInput in = prepare_inflation(circle_stroke(512, 384, 170.6667, 200), view, {});
  EXPECT_NEAR(in.width, 1.0, 0.01);
  EXPECT_LT(in.centroid.norm(), 1e-3);
  const auto c = inflation_constraints(in, view, {});
  ASSERT_EQ(c.size(), 2 * in.contour.size() + 2);
  // Zero points on the contour at z = 0, plus points 0.05 outward, and +-1.5 width on the axis.
  for (std::size_t i = 0; i < in.contour.size(); ++i) {
    EXPECT_EQ(c[2 * i].value, 0.0);
    EXPECT_NEAR(c[2 * i].position.z(), 0.0, 1e-12);
    EXPECT_NEAR(c[2 * i + 1].position.head<2>().norm() - c[2 * i].position.head<2>().norm(), 0.05, 1e-3);
  }
  EXPECT_NEAR(std::abs(c[c.size() - 1].position.z()), 1.5 * in.width, 1e-9);
}

TEST(Inflation, ClockwiseStrokesAreTurnedAround) {
  Stroke cw = circle_stroke(512, 384, 100);
  std::reverse(cw.points.begin(), cw.points.end());
  const InflationInput a = prepare_inflation(cw, View{}, {});
  const InflationInput b = prepare_inflation(circle_stroke(512, 384, 100), View{}, {});
  double area_a = 0;
  for (std::size_t i = 0; i < a.contour.size(); ++i) {
    const auto& p = a.contour[i];
    const auto& q = a.contour[(i + 1) % a.contour.size()];
    area_a += p.x() * q.y() - p.y() * q.x();
  }
  EXPECT_GT(area_a, 0.0);
  EXPECT_NEAR(a.width, b.width, 1e-3);
}

}  // namespace
}  // namespace inkshape::core

namespace inkshape::core {
namespace {

Stroke pressed(Stroke s, double pressure) {
  for (StrokePoint& p : s.points) p.pressure = pressure;
  return s;
}

TEST(PressureDepth, TheMeanPressureMapsToTheDepthLinearly) {
  const Stroke s = test_fixtures::circle_stroke(400, 300, 100);
  EXPECT_DOUBLE_EQ(pressure_depth_scale(pressed(s, 0.5)), 1.0);
  EXPECT_DOUBLE_EQ(pressure_depth_scale(pressed(s, 0.0)), 0.4);
  EXPECT_DOUBLE_EQ(pressure_depth_scale(pressed(s, 1.0)), 1.6);
  EXPECT_DOUBLE_EQ(pressure_depth_scale(pressed(s, 7.0)), 1.6);  // clamped
  EXPECT_DOUBLE_EQ(pressure_depth_scale(Stroke{}), 1.0);
}

// A light and a firm copy of one stroke: flatter and rounder, with one silhouette.
TEST(PressureDepth, ALightStrokeIsFlatterAndAFirmOneRounderWithTheSameSilhouette) {
  const View view{};
  const Stroke s = test_fixtures::ellipse_stroke(500, 380, 180, 110);
  BlobOptions on;
  on.inflation.pressure_depth = true;
  const Blob light = inflate_stroke(pressed(s, 0.15), view, on);
  const Blob firm = inflate_stroke(pressed(s, 0.9), view, on);
  const Blob seed = inflate_stroke(pressed(s, 0.15), view, {});  // off: pressure changes nothing
  auto depth = [](const Blob& b) {
    const auto [lo, hi] = b.mesh.bounds();
    return (hi - lo).z();
  };
  EXPECT_GT(depth(firm), 1.3 * depth(light)) << depth(firm) << " " << depth(light);
  EXPECT_GT(depth(seed), depth(light));
  EXPECT_LT(depth(seed), depth(firm));
  EXPECT_GE(intersection_over_union(rasterize_silhouette(light.mesh, view), rasterize_silhouette(firm.mesh, view)),
            0.99);
}

// A stroke far longer than the canvas (a session file or a kiosk's own strokes may hold one: a
// point 10^6 px off, found by fuzzing, made 500,000 points and a crossing test of 52 s) is
// resampled to at most max_points more than it had; strokes on the canvas keep the 15 px spacing.
TEST(Inflation, AStrokeFarLongerThanTheCanvasHasBoundedPoints) {
  const View view{};
  Stroke square;
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {1e6, 0.0}, {1e6, 1e6}, {0.0, 1e6}, {0.0, 0.0}})
    square.points.push_back({x, y, 0.5, 0.0});
  const InflationOptions o;
  EXPECT_LE(prepare_inflation(square, view, o).contour.size(), o.max_points + square.points.size());
  InflationOptions uncapped;
  uncapped.max_points = std::numeric_limits<std::size_t>::max();
  const Stroke round = circle_stroke(512, 384, 120, 64);
  EXPECT_EQ(prepare_inflation(round, view, o).contour.size(), prepare_inflation(round, view, uncapped).contour.size());
}

}  // namespace
}  // namespace inkshape::core
