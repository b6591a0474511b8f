#include "inkshape/core/contour/self_intersections.h"

#include <gtest/gtest.h>

namespace inkshape::core {
namespace {

Mesh tetrahedron(const Eigen::Vector3d& at) {
  Mesh m;
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)})
    m.positions.push_back(at + p);
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

Mesh both(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const auto n = static_cast<std::uint32_t>(a.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
  return m;
}

TEST(SelfIntersections, SeparateSolidsDoNotIntersect) {
  EXPECT_EQ(count_self_intersections(tetrahedron({0, 0, 0})), 0u);
  EXPECT_EQ(count_self_intersections(both(tetrahedron({0, 0, 0}), tetrahedron({3, 0, 0}))), 0u);
}

TEST(SelfIntersections, InterpenetratingSolidsDo) {
  EXPECT_GT(count_self_intersections(both(tetrahedron({0, 0, 0}), tetrahedron({0.2, 0.2, 0.2}))), 0u);
}

}  // namespace
}  // namespace inkshape::core
