#include "inkshape/core/geometry/mesh.h"

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

/// The unit cube [0, 1]^3 with outward, counter-clockwise triangles.
Mesh unit_cube() {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.normals = m.positions;
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TEST(Mesh, VolumeIsPositiveForOutwardTriangles) {
  EXPECT_NEAR(mesh_volume(unit_cube()), 1.0, 1e-12);
  Mesh inward = unit_cube();
  for (auto& t : inward.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(mesh_volume(inward), -1.0, 1e-12);
}

// A cube's corner normals point out along its diagonal; a vertex no triangle uses gets +z.
TEST(Mesh, VertexNormalsAreTheAreaWeightedFaceNormals) {
  Mesh m = unit_cube();
  m.positions.emplace_back(5, 5, 5);
  compute_vertex_normals(m);
  ASSERT_EQ(m.normals.size(), 9u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(m.normals[i].norm(), 1.0, 1e-12);
    EXPECT_GT(m.normals[i].dot(m.positions[i] - Eigen::Vector3d(0.5, 0.5, 0.5)), 0.5);
  }
  EXPECT_EQ(m.normals[8], Eigen::Vector3d::UnitZ());
}

TEST(Mesh, TransformMovesPositionsAndTurnsNormals) {
  const Eigen::Isometry3d t = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  const Mesh m = unit_cube().transformed(t);
  EXPECT_TRUE(m.positions[1].isApprox(Eigen::Vector3d(1, 3, 3)));
  EXPECT_TRUE(m.normals[1].isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_NEAR(mesh_volume(m), 1.0, 1e-12);
  const auto [lo, hi] = m.bounds();
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(0, 2, 3)));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(1, 3, 4)));
  EXPECT_EQ(Mesh{}.bounds().first, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace inkshape::core
