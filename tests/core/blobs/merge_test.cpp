#include <gtest/gtest.h>

#include "inkshape/core/geometry/mesh_topology.h"
#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/sketch/errors.h"


#include "blob_fixtures.h"
#include "hand_drawn.h"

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

// The two bundled blobs as a hand draws them (wobble, jitter, uneven spacing, loops that stop short
// or run on; each one stroke): the merge is one closed sphere within the tolerance, and its
// surface, whose centres the selection fitted round by round, is the interpolant of those centres
// fitted at once (VariationalImplicit::fit, an independent solve).
TEST(Merge, HandDrawnBlobsMergeIntoTheInterpolantOfTheirCentres) {
  test_hand::HandOptions hand;
  hand.piece_probability = 0;  // a blob is one stroke
  for (const std::uint32_t seed : {3u, 8u, 21u}) {
    const Sketch drawn = test_hand::hand_drawn(sketch("two_blobs"), seed, hand);
    const View view{drawn.canvas};
    Scene scene;
    const PartId a = add_blob(scene, inflate_stroke(drawn.strokes.at(0), view, {}), view, "a");
    const PartId b = add_blob(scene, inflate_stroke(drawn.strokes.at(1), view, {}), view, "b");
    const MergeReport r = merge_parts(scene, {a, b}, {}, {}, view, {});
    const MeshTopology t = mesh_topology(scene.world_mesh(r.merged));
    EXPECT_TRUE(t.closed && t.manifold && t.oriented) << seed;
    EXPECT_EQ(t.components, 1) << seed;
    EXPECT_EQ(t.genus, 0) << seed;
    EXPECT_LE(r.max_error, MergeOptions{}.selection.tolerance * 1.0001 + 1e-3) << seed;
    const VariationalImplicit& grown = scene.part(r.merged).blob()->surface;
    const VariationalImplicit once = VariationalImplicit::fit(grown.constraints());
    double worst = 0;
    for (const Constraint& c : grown.constraints()) {
      const Eigen::Vector3d x = c.position + 0.05 * Eigen::Vector3d::Random();
      worst = std::max(worst, std::abs(grown.value(x) - once.value(x)));
    }
    EXPECT_LT(worst, 1e-6) << seed;
  }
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

// The merged cell follows the smallest part down to the largest's width over max_width_ratio, no
// further: a sliver (found by fuzzing: a 3-point stroke merged with a cylinder took 12 s and made a
// 36 MB mesh) would otherwise set a cell that makes the merged surface millions of cells.
TEST(Merge, APartFarNarrowerThanTheOthersDoesNotSetTheCell) {
  const BlobOptions blobs;
  const MergeOptions o;
  EXPECT_DOUBLE_EQ(merged_width({2.0, 0.5}, blobs, o), std::min(2.0, 0.5 * blobs.cells_per_width / o.min_cells_small));
  EXPECT_DOUBLE_EQ(merged_width({2.0, 1e-4}, blobs, o), 2.0 / o.max_width_ratio);
  const View view{};
  Scene scene;
  const PartId a = add_blob(scene, inflate_stroke(circle_stroke(400, 400, 150), view, {}), view, "a");
  Stroke sliver;
  sliver.points = {{520, 384}, {519, 368}, {516, 353}, {520, 384}};
  const PartId b = add_blob(scene, inflate_stroke(sliver, view, {}), view, "sliver");
  try {
    const MergeReport r = merge_parts(scene, {a, b}, {}, {}, view, {});
    const MeshTopology t = mesh_topology(scene.world_mesh(r.merged));
    EXPECT_TRUE(t.closed && t.manifold && t.oriented);
    EXPECT_LE(scene.world_mesh(r.merged).triangles.size(), ImplicitRemeshOptions{}.max_triangles);
  } catch (const InvalidOperation&) {  // nothing of the sliver outside the big blob: also an answer
    EXPECT_EQ(scene.size(), 2u);
  }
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
