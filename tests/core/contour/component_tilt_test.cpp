#include "inkshape/core/contour/component_tilt.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "inkshape/core/contour/embedding.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

std::vector<Eigen::Vector2d> ellipse(double a, double b, double turn_degrees, const Eigen::Vector2d& centre, int n = 120) {
  const double c = std::cos(turn_degrees * std::numbers::pi / 180), s = std::sin(turn_degrees * std::numbers::pi / 180);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) {
    const double u = 2 * std::numbers::pi * i / n;
    const Eigen::Vector2d q(a * std::cos(u), b * std::sin(u));
    out.push_back(centre + Eigen::Vector2d(c * q.x() - s * q.y(), s * q.x() + c * q.y()));
  }
  return out;
}

// An ellipse is the view of the circle tilted by acos(b / a) about its long axis: the most compact
// plane is that circle's, its gradient across the long axis, pointing up the drawing.
TEST(ComponentTilt, AnEllipseLiftsToTheCircleItIsTheViewOf) {
  for (double tilt : {20.0, 45.0, 66.0})
    for (double turn : {0.0, 30.0, 100.0}) {
      const ComponentTilt t = most_compact_tilt({ellipse(100, 100 * std::cos(tilt * std::numbers::pi / 180), turn, {50, -40})});
      EXPECT_NEAR(t.tilt_degrees, tilt, 0.5) << tilt << " " << turn;
      const Eigen::Vector2d long_axis(std::cos(turn * std::numbers::pi / 180), std::sin(turn * std::numbers::pi / 180));
      EXPECT_NEAR(t.gradient.normalized().dot(long_axis), 0.0, 0.02) << tilt << " " << turn;
      EXPECT_GE(t.gradient.y(), 0.0);
      EXPECT_NEAR((t.centre - Eigen::Vector2d(50, -40)).norm(), 0.0, 1e-6);
    }
  EXPECT_NEAR(most_compact_tilt({ellipse(80, 80, 0, {0, 0})}).tilt_degrees, 0.0, 0.1);
}

// A ring's two rims, the outer one rounder in view than the tube's centre line and the inner one
// flatter, agree on the tilt between them (the torus R = 1.5, r = 0.55 tilted 40 degrees: the
// outer rim alone says 34, the inner one 51).
TEST(ComponentTilt, TwoRimsOfARingAgreeOnItsTilt) {
  const double t = 40 * std::numbers::pi / 180, R = 150, r = 55;
  const ComponentTilt both = most_compact_tilt(
      {ellipse(R + r, R * std::cos(t) + r, 0, {0, 0}), ellipse(R - r, R * std::cos(t) - r, 0, {0, 0})});
  EXPECT_NEAR(both.tilt_degrees, 40.0, 4.0);
}

// A body whose contour generator is one loop (a sphere, the bean) keeps its depth: a round body
// drawn as an ellipse is an ellipsoid, not a tilted disc. The tilted torus's plane has its top near
// the eye, as the embedding says (its near tube, at the bottom of the hole's view, passes in front
// of the far one), and tilts it by about what the torus is tilted.
TEST(ComponentTilt, OnlyRingsTiltAndTheEmbeddingPicksTheMirror) {
  for (const char* name : {"bean", "two_blobs"}) {
    const Paneled p = paneled(labeled(name));
    const std::vector<double> e = embed_paneling(p.drawing, p.triangulation, p.paneling);
    for (const ComponentTilt& t : ring_tilts(p.triangulation, p.paneling, e)) EXPECT_EQ(t.gradient.norm(), 0.0) << name;
  }
  const Paneled p = paneled(tilted_torus());
  const std::vector<double> e = embed_paneling(p.drawing, p.triangulation, p.paneling);
  const std::vector<ComponentTilt> tilts = ring_tilts(p.triangulation, p.paneling, e);
  std::vector<double> z;
  for (std::size_t v = 0; v < tilts.size(); ++v)
    z.push_back(tilts[v].depth(p.triangulation.points[static_cast<std::size_t>(p.paneling.point[v])]));
  std::size_t top = 0, bottom = 0;
  for (std::size_t v = 0; v < z.size(); ++v) {
    const double y = p.triangulation.points[static_cast<std::size_t>(p.paneling.point[v])].y();
    if (y > p.triangulation.points[static_cast<std::size_t>(p.paneling.point[top])].y()) top = v;
    if (y < p.triangulation.points[static_cast<std::size_t>(p.paneling.point[bottom])].y()) bottom = v;
  }
  EXPECT_GT(z[top], z[bottom]);
  const double rise = (p.triangulation.points[static_cast<std::size_t>(p.paneling.point[top])] -
                       p.triangulation.points[static_cast<std::size_t>(p.paneling.point[bottom])]).y();
  const double tilt = std::atan((z[top] - z[bottom]) / rise) * 180 / std::numbers::pi;
  EXPECT_GT(tilt, 50.0);
  EXPECT_LT(tilt, 75.0);
}

}  // namespace
}  // namespace inkshape::core
