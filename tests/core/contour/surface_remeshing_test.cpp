#include "inkshape/core/contour/surface_remeshing.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/geometry/silhouette.h"

#include "contour_fixtures.h"
#include "mesh_angles.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// The seed's remesh before smoothing (§3.7.1), on the inflated bean: the topology and the silhouette
// stay, the triangles become well shaped.
TEST(SurfaceRemeshing, KeepsTopologyAndSilhouetteAndEvensTriangles) {
  ContourSurfaceOptions plain;
  ContourSurfaceOptions remeshed;
  remeshed.remesh = true;
  const ContourSurface a = build_contour_surface(sketch("bean"), plain);
  const ContourSurface b = build_contour_surface(sketch("bean"), remeshed);
  ASSERT_TRUE(b.remeshed);
  const MeshTopology t = mesh_topology(b.mesh);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.genus, 0);
  EXPECT_GE(intersection_over_union(rasterize_silhouette(a.mesh, View{}), rasterize_silhouette(b.mesh, View{})), 0.99);
  EXPECT_LT(share_with_angle_under(b.mesh, 20), 0.01);
  EXPECT_LT(share_with_angle_under(b.mesh, 20), share_with_angle_under(a.mesh, 20));
}

TEST(SurfaceRemeshing, AnOpenMeshIsKeptAsItIs) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  const SurfaceRemeshing r = remesh_surface(m, {{0, 1}});
  EXPECT_EQ(r.mesh.triangles.size(), 1u);
}

// CGAL's precondition: no protected edge longer than 4/3 of the target. A cube remeshed at a tenth of
// its side with one edge protected: that edge is split on itself first, so its line stays in the
// mesh, and the result is the closed cube, finer.
TEST(SurfaceRemeshing, AProtectedEdgeLongerThanTheTargetIsSplitOnItself) {
  Mesh cube;
  for (int i = 0; i < 8; ++i) cube.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  SurfaceRemeshingOptions o;
  o.target_edge = 0.1;
  const SurfaceRemeshing r = remesh_surface(cube, {{0, 1}}, o);
  ASSERT_TRUE(r.remeshed);
  const MeshTopology t = mesh_topology(r.mesh);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_GT(r.mesh.triangles.size(), 200u);
  int on_edge = 0;  // vertices on the protected edge, y = z = 0
  for (const auto& p : r.mesh.positions) on_edge += std::abs(p.y()) < 1e-9 && std::abs(p.z()) < 1e-9;
  EXPECT_GE(on_edge, 9);
}

}  // namespace
}  // namespace inkshape::core
