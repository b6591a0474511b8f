#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"
#include "mesh_angles.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// Figure 4.3: the guidance stroke bridges two blobs that do not touch.
TEST(GuidedMerge, JoinsSeparatedBlobsIntoOneComponent) {
  const View view{};
  Scene scene;
  const PartId a = add_blob(scene, inflate_stroke(circle_stroke(360, 400, 100), view, {}), view, "body");
  const PartId b = add_blob(scene, inflate_stroke(circle_stroke(640, 400, 80), view, {}), view, "head");
  ASSERT_EQ(mesh_topology(scene.world_mesh(a)).components, 1);
  // From the top of one silhouette to the top of the other, sagging a little.
  const Stroke guide =
      line_stroke({{360 + 100 * 0.7071, 400 - 100 * 0.7071}, {500, 360}, {640 - 80 * 0.7071, 400 - 80 * 0.7071}});
  const MergeReport r = merge_parts_guided(scene, a, b, guide, view, {}, {}, {});
  ASSERT_EQ(scene.size(), 1u);
  const Mesh m = scene.world_mesh(r.merged);
  const MeshTopology t = mesh_topology(m);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.components, 1);
  // Its display mesh is remeshed like every blob's (docs/implicit_surfaces.md §4).
  EXPECT_LE(share_with_angle_under(m, 20), 0.01);
  EXPECT_EQ(share_with_angle_under(m, 5), 0.0);
  EXPECT_LT(m.triangles.size(), 12000u);
  // The bridge passes near the guidance stroke's middle point.
  const Eigen::Vector3d mid = view.canvas_to_world(500, 360);
  double nearest = 1e9;
  for (const Eigen::Vector3d& p : m.positions) nearest = std::min(nearest, (p.head<2>() - mid.head<2>()).norm());
  EXPECT_LT(nearest * view.pixels_per_unit(), 8.0);
}

TEST(GuidedMerge, AStrokeFarFromTheSilhouettesIsRefused) {
  const View view{};
  Scene scene;
  const PartId a = add_blob(scene, inflate_stroke(circle_stroke(360, 400, 100), view, {}), view, "a");
  const PartId b = add_blob(scene, inflate_stroke(circle_stroke(640, 400, 80), view, {}), view, "b");
  const Scene before = scene;
  EXPECT_THROW(merge_parts_guided(scene, a, b, line_stroke({{500, 100}, {520, 80}}), view, {}, {}, {}),
               InvalidOperation);
  EXPECT_THROW(merge_parts_guided(scene, a, a, line_stroke({{460, 400}, {460, 300}}), view, {}, {}, {}),
               InvalidOperation);
  EXPECT_EQ(scene, before);
}

}  // namespace
}  // namespace inkshape::core
