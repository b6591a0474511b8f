#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(Merge, TwoOverlappingBlobsBecomeOneClosedManifold) {
  const View view{};
  Scene scene;
  const PartId a = add_blob(scene, inflate_stroke(circle_stroke(420, 400, 110), view, {}), view, "a");
  const PartId b = add_blob(scene, inflate_stroke(circle_stroke(580, 400, 110), view, {}), view, "b");
  const MergeReport r = merge_parts(scene, {a, b}, {}, {}, view, {});
  ASSERT_EQ(scene.size(), 1u);
  const Mesh m = scene.world_mesh(r.merged);
  const MeshTopology t = mesh_topology(m);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.genus, 0);
  EXPECT_LE(r.max_error, MergeOptions{}.selection.tolerance * 1.0001 + 1e-3);  // converged or capped
  EXPECT_LT(r.centres, r.candidates);                                          // centre selection reduced the fit
  // It spans both blobs.
  const auto [lo, hi] = m.bounds();
  EXPECT_NEAR(lo.x(), (310 - 512) * 6.0 / 1024, 0.05);
  EXPECT_NEAR(hi.x(), (690 - 512) * 6.0 / 1024, 0.05);
}

// A big blob and a small one that barely overlap: the merged surface's neck is far thinner than
// its width, where a coarse lattice splits it, and the merge still makes one closed piece of a
// bounded size. (The fitted surface itself has a small handle at the neck: genus 1.)
TEST(Merge, AThinNeckStaysOnePiece) {
  const View view{};
  Scene scene;
  const PartId a = add_blob(scene, inflate_stroke(circle_stroke(400, 400, 150), view, {}), view, "a");
  const PartId b = add_blob(scene, inflate_stroke(circle_stroke(580, 400, 34), view, {}), view, "b");
  const MergeReport r = merge_parts(scene, {a, b}, {}, {}, view, {});
  const Mesh m = scene.world_mesh(r.merged);
  const MeshTopology t = mesh_topology(m);
  EXPECT_TRUE(t.closed && t.manifold && t.oriented);
  EXPECT_EQ(t.components, 1);
  EXPECT_LE(m.triangles.size(), ImplicitRemeshOptions{}.max_triangles);
}

TEST(Merge, TakesTheFirstsPlaceAndAdoptsTheSecondsChildren) {
  Session s = session_of("animal_blobs");
  Scene scene = s.scene();
  const std::vector<PartId> ids = scene.ids();
  const PartId body = ids[0], leg = ids[1];
  const MergeReport r = merge_parts(scene, {body, leg}, {}, {}, s.view(), {});
  EXPECT_EQ(scene.size(), 6u);
  EXPECT_EQ(scene.part(r.merged).parent, kNoPart);
  EXPECT_EQ(scene.part(r.merged).children.size(), 5u);
}

TEST(Merge, SelfAndSingleMergesAreErrorsThatChangeNothing) {
  Session s = session_of("two_blobs");
  Scene scene = s.scene();
  const PartId a = scene.ids()[0];
  EXPECT_THROW(merge_parts(scene, {a, a}, {}, {}, s.view(), {}), InvalidOperation);
  EXPECT_THROW(merge_parts(scene, {a}, {}, {}, s.view(), {}), InvalidOperation);
  EXPECT_THROW(merge_parts(scene, {a, 999}, {}, {}, s.view(), {}), InvalidOperation);
  EXPECT_EQ(scene, s.scene());
}

}  // namespace
}  // namespace inkshape::core
