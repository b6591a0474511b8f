#include "inkshape/core/geometry/mesh_topology.h"

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

Mesh tetrahedron() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TEST(MeshTopology, ClosedOrientedSphere) {
  const MeshTopology t = mesh_topology(tetrahedron());
  EXPECT_TRUE(t.closed);
  EXPECT_TRUE(t.manifold);
  EXPECT_TRUE(t.oriented);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.genus, 0);
  EXPECT_NEAR(mesh_volume(tetrahedron()), 1.0 / 6.0, 1e-12);
}

TEST(MeshTopology, Torus) {
  // A 4 x 4 grid torus.
  Mesh m;
  const int n = 4;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m.positions.push_back({double(i), double(j), 0});
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(((i + n) % n) * n + (j + n) % n); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const MeshTopology t = mesh_topology(m);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.genus, 1);
}

TEST(MeshTopology, OpenFlippedAndPinched) {
  Mesh open = tetrahedron();
  open.triangles.pop_back();
  EXPECT_FALSE(mesh_topology(open).closed);
  EXPECT_EQ(mesh_topology(open).genus, -1);

  Mesh flipped = tetrahedron();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_TRUE(mesh_topology(flipped).closed);
  EXPECT_FALSE(mesh_topology(flipped).oriented);

  // Two tetrahedra sharing one vertex: closed, but the shared vertex has two fans.
  Mesh pinched = tetrahedron();
  for (const auto& p : tetrahedron().positions) pinched.positions.push_back(-p);
  for (auto t : tetrahedron().triangles) {
    for (auto& v : t) v = v == 0 ? 0 : v + 4;
    std::swap(t[1], t[2]);  // mirrored: keep outward orientation
    pinched.triangles.push_back(t);
  }
  const MeshTopology t = mesh_topology(pinched);
  EXPECT_TRUE(t.closed);
  EXPECT_FALSE(t.manifold);
}

}  // namespace
}  // namespace inkshape::core
