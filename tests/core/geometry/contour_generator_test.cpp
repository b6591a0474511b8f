#include "inkshape/core/geometry/contour_generator.h"

#include <cmath>

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

/// A unit sphere as a latitude-longitude mesh with exact normals.
Mesh sphere(int rings = 24, int segments = 48) {
  Mesh m;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
      m.positions.emplace_back(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
    }
  m.normals = m.positions;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const auto a = static_cast<std::uint32_t>(i * segments + j),
                 b = static_cast<std::uint32_t>(i * segments + (j + 1) % segments);
      m.triangles.push_back({a, b, a + static_cast<std::uint32_t>(segments)});
      m.triangles.push_back({b, b + static_cast<std::uint32_t>(segments), a + static_cast<std::uint32_t>(segments)});
    }
  return m;
}

// Seen from +z, a sphere's contour generator is its equator in the z = 0 plane, with normals
// perpendicular to the view.
TEST(ContourGenerator, SphereSeenFromTheFrontIsItsGreatCircle) {
  const View view;
  const std::vector<SilhouettePoint> c = contour_generator(sphere(), view);
  ASSERT_GT(c.size(), 40u);
  for (const SilhouettePoint& p : c) {
    EXPECT_NEAR(p.position.z(), 0.0, 1e-9);
    EXPECT_NEAR(p.position.norm(), 1.0, 0.01);
    EXPECT_NEAR(p.normal.dot(view.toward_eye()), 0.0, 1e-9);
  }
}

// Turned to look along -x, the generator lies in the x = 0 plane.
TEST(ContourGenerator, FollowsTheView) {
  View view;
  view.rotation = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix().transpose();
  for (const SilhouettePoint& p : contour_generator(sphere(), view))
    EXPECT_NEAR(p.position.dot(view.toward_eye()), 0.0, 1e-9);
}

}  // namespace
}  // namespace inkshape::core
