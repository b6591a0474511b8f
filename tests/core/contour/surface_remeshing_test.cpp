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

}  // namespace
}  // namespace inkshape::core
