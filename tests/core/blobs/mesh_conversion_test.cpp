#include "inkshape/core/blobs/mesh_conversion.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/curves/generalized_cylinder.h"
#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {
namespace {

// seed §4.2: a closed mesh (a capped tube) becomes an implicit surface whose zero set passes by
// the mesh's vertices and encloses about the same volume.
TEST(MeshConversion, ATubeBecomesABlobOfTheSameShape) {
  std::vector<Eigen::Vector3d> axis;
  for (int i = 0; i <= 30; ++i) axis.emplace_back(-1.5 + 0.1 * i, 0.2 * std::sin(0.1 * i), 0);
  const Mesh tube = generalized_cylinder(axis, std::vector<CrossSection>(axis.size(), circle_section(0.35, 32)));
  const MergedBlob b = blob_from_mesh(tube, 0.7, BlobOptions{});
  const MeshTopology t = mesh_topology(b.blob.mesh);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.components, 1);
  EXPECT_NEAR(mesh_volume(b.blob.mesh) / mesh_volume(tube), 1.0, 0.05);
  // Every vertex of the tube is near the zero set: |f| over |grad f| is a distance estimate.
  double worst = 0;
  for (const Eigen::Vector3d& v : tube.positions) {
    Eigen::Vector3d g;
    const double f = b.blob.surface.value_and_gradient(v, g);
    worst = std::max(worst, std::abs(f) / g.norm());
  }
  EXPECT_LT(worst, 0.03);  // world units: 5 px on the 1024 px canvas
}

TEST(MeshConversion, AMeshTooSmallOrAWidthOfZeroIsRefused) {
  Mesh tiny;
  tiny.positions = {{0, 0, 0}, {1e-4, 0, 0}, {0, 1e-4, 0}};
  tiny.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  tiny.triangles = {{0, 1, 2}};
  EXPECT_THROW((void)blob_from_mesh(tiny, 0.5, BlobOptions{}), InvalidInput);
  EXPECT_THROW((void)blob_from_mesh(tiny, 0, BlobOptions{}), InvalidInput);
}

}  // namespace
}  // namespace inkshape::core
