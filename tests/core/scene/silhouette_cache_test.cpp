#include "inkshape/core/scene/silhouette_cache.h"

#include <gtest/gtest.h>

#include "blob_fixtures.h"
#include "inkshape/core/scene/hierarchy.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

void expect_same_choice(const ParentChoice& a, const ParentChoice& b) {
  EXPECT_EQ(a.parent, b.parent);
  EXPECT_EQ(a.by_proximity, b.by_proximity);
  EXPECT_DOUBLE_EQ(a.ratio, b.ratio);
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    EXPECT_EQ(a.candidates[i].first, b.candidates[i].first);
    EXPECT_DOUBLE_EQ(a.candidates[i].second, b.candidates[i].second);
  }
}

// Every stroke of the animal over the scene of the others, and a blob just beside the body (the
// proximity rule): the cache changes nothing of the choice, only how often parts are rasterized.
TEST(SilhouetteCache, TheParentSearchChoosesTheSameWithIt) {
  const Session s = session_of("animal_blobs");
  const Scene& scene = s.scene();
  SilhouetteCache cache;
  for (const Stroke& stroke : sketch("animal_blobs").strokes) {
    const Blob b = inflate_stroke(stroke, s.view(), {});
    expect_same_choice(choose_parent(scene, b.mesh, s.view(), {}, &cache), choose_parent(scene, b.mesh, s.view()));
  }
  const Blob beside = inflate_stroke(circle_stroke(80, 60, 30), s.view(), {});
  expect_same_choice(choose_parent(scene, beside.mesh, s.view(), {}, &cache), choose_parent(scene, beside.mesh, s.view()));
  EXPECT_EQ(cache.size(), scene.size());
}

TEST(SilhouetteCache, APartIsRasterizedAgainOnlyWhenItsShapeOrPlaceOrTheViewChanged) {
  const View view{};
  Scene scene;
  const PartId a = add_blob(scene, inflate_stroke(circle_stroke(400, 380, 100), view, {}), view, "a");
  SilhouetteCache cache;
  const Silhouette* first = &cache.of(scene, a, view);
  const std::vector<std::uint8_t> pixels = first->covered;
  const int left = first->x0;
  EXPECT_EQ(&cache.of(scene, a, view), first);
  EXPECT_EQ(cache.of(scene, a, view).covered, pixels);
  // Moved 50 px right: the silhouette moves with it.
  Eigen::Isometry3d moved = scene.world_transform(a);
  moved.translation() += view.canvas_delta_to_world(50, 0);
  scene.set_world_transform(a, moved);
  const Silhouette& after_move = cache.of(scene, a, view);
  EXPECT_NEAR(after_move.x0, left + 50, 1);
  EXPECT_EQ(after_move.area(), rasterize_silhouette(scene.world_mesh(a), view).area());
  // A new shape (a smaller blob in its place).
  scene.edit(a).shape = make_shape(inflate_stroke(circle_stroke(450, 380, 30), view, {}).mesh, scene.part(a).shape->payload);
  EXPECT_EQ(cache.of(scene, a, view).area(), rasterize_silhouette(scene.world_mesh(a), view).area());
  // Another view.
  View turned = view;
  turned.rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_EQ(cache.of(scene, a, turned).area(), rasterize_silhouette(scene.world_mesh(a), turned).area());
}

TEST(SilhouetteCache, RemovedPartsAreForgotten) {
  const View view{};
  Scene scene;
  const PartId a = add_blob(scene, inflate_stroke(circle_stroke(300, 380, 80), view, {}), view, "a");
  const PartId b = add_blob(scene, inflate_stroke(circle_stroke(700, 380, 80), view, {}), view, "b");
  SilhouetteCache cache;
  cache.of(scene, a, view);
  cache.of(scene, b, view);
  scene.remove(a);
  cache.forget_missing(scene);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_THROW(cache.of(scene, a, view), InvalidOperation);
}

}  // namespace
}  // namespace inkshape::core
