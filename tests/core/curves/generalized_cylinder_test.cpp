#include "inkshape/core/curves/generalized_cylinder.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/curves/bishop_frames.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/sketch/errors.h"

#include "curve_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

CrossSection triangle_section(int samples) { return star_section({{0.35, 0}, {-0.2, 0.3}, {-0.2, -0.3}}, samples); }

// seed §5.1.3: a tube from a circle section at one end to a triangle at the other, along a cord
// with a bump: a closed, outward, genus-0 surface whose rings lie on the planes normal to the curve
// and whose radius at every angle runs monotonically from one section to the other.
TEST(GeneralizedCylinder, ACircleToTriangleTubeIsClosedAndInterpolatesMonotonically) {
  const std::vector<Eigen::Vector3d> backbone = sampled(cord, 60);
  const int n = 48;
  const std::vector<double> at = arc_length_fractions(backbone);
  const std::vector<CrossSection> sections =
      sections_along({{0, circle_section(0.25, n)}, {1, triangle_section(n)}}, at);
  for (int caps : {6, 0}) {
    CylinderOptions o;
    o.cap_rings = caps;
    const Mesh m = generalized_cylinder(backbone, sections, o);
    const MeshTopology t = mesh_topology(m);
    EXPECT_TRUE(t.closed && t.manifold && t.oriented) << caps;
    EXPECT_EQ(t.genus, 0);
    EXPECT_EQ(t.components, 1);
    EXPECT_GT(mesh_volume(m), 0);
    ASSERT_EQ(m.normals.size(), m.positions.size());
  }
  const Mesh m = generalized_cylinder(backbone, sections, {0});
  const std::vector<BishopFrame> f = bishop_frames(backbone);
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    const double way = sections.back().radius[k] >= sections.front().radius[k] ? 1 : -1;
    double last = sections.front().radius[k];
    for (std::size_t i = 0; i < backbone.size(); ++i) {
      const Eigen::Vector3d d = m.positions[i * static_cast<std::size_t>(n) + k] - backbone[i];
      EXPECT_NEAR(d.dot(f[i].tangent), 0, 1e-12);
      const double r = d.norm();
      EXPECT_NEAR(r, sections[i].radius[k], 1e-12);
      EXPECT_GE((r - last) * way, -1e-12) << "ring " << i << " angle " << k;  // never back
      last = r;
    }
    EXPECT_NEAR(last, sections.back().radius[k], 1e-12);
  }
}

TEST(GeneralizedCylinder, BadSectionsAreRefused) {
  const std::vector<Eigen::Vector3d> backbone = sampled(cord, 10);
  EXPECT_THROW((void)generalized_cylinder(backbone, {circle_section(0.2, 16)}), InvalidInput);
  std::vector<CrossSection> zero(backbone.size(), circle_section(0.2, 16));
  zero[3].radius[2] = 0;
  EXPECT_THROW((void)generalized_cylinder(backbone, zero), InvalidInput);
  EXPECT_THROW((void)generalized_cylinder({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}},
                                          std::vector<CrossSection>(3, circle_section(0.2, 8))),
               InvalidInput);
}

}  // namespace
}  // namespace inkshape::core
