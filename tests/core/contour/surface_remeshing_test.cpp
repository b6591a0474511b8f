#include "inkshape/core/contour/surface_remeshing.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/geometry/silhouette.h"

#include "contour_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

double share_under_20_degrees(const Mesh& m) {
  std::size_t n = 0;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d u = m.positions[t[(c + 1) % 3]] - m.positions[t[c]];
      const Eigen::Vector3d w = m.positions[t[(c + 2) % 3]] - m.positions[t[c]];
      if (std::acos(std::clamp(u.normalized().dot(w.normalized()), -1.0, 1.0)) < 20 * M_PI / 180) {
        ++n;
        break;
      }
    }
  return static_cast<double>(n) / static_cast<double>(m.triangles.size());
}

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
  EXPECT_LT(share_under_20_degrees(b.mesh), 0.01);
  EXPECT_LT(share_under_20_degrees(b.mesh), share_under_20_degrees(a.mesh));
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
