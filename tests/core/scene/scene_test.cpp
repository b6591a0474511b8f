#include <gtest/gtest.h>

#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(Scene, ReparentAndRemoveKeepWorldPlacement) {
  Session s = session_of("animal_blobs");
  Scene scene = s.scene();
  const Eigen::Matrix4d leg = scene.world_transform(2).matrix();
  scene.set_world_transform(1, Eigen::Translation3d(0.3, 0.1, 0) * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                                   scene.world_transform(1));
  const Eigen::Matrix4d leg_moved = scene.world_transform(2).matrix();
  EXPECT_GT((leg_moved - leg).norm(), 0.1);  // followed its parent
  scene.reparent(2, kNoPart);
  EXPECT_LT((scene.world_transform(2).matrix() - leg_moved).norm(), 1e-12);
  scene.reparent(2, 3);
  EXPECT_LT((scene.world_transform(2).matrix() - leg_moved).norm(), 1e-12);
  EXPECT_EQ(scene.part(3).children, std::vector<PartId>{2});
  // Removing 3 hands 2 back to 3's parent, where it stays.
  scene.remove(3);
  EXPECT_EQ(scene.part(2).parent, 1u);
  EXPECT_LT((scene.world_transform(2).matrix() - leg_moved).norm(), 1e-12);
  EXPECT_FALSE(scene.contains(3));
}

TEST(Scene, CyclesAndUnknownPartsAreRefused) {
  Session s = session_of("animal_blobs");
  Scene scene = s.scene();
  EXPECT_THROW(scene.reparent(1, 2), InvalidOperation);  // 2 is inside 1
  EXPECT_THROW(scene.part(99), InvalidOperation);
  EXPECT_THROW(scene.remove(99), InvalidOperation);
  EXPECT_EQ(scene, s.scene());
  // Ids are never reused.
  scene.remove(7);
  const PartId id = add_blob(scene, inflate_stroke(circle_stroke(900, 100, 40), View{}, {}), View{}, "new");
  EXPECT_EQ(id, 8u);
}

TEST(Scene, CentreOfMassOfASymmetricBlobIsItsCentre) {
  const Blob b = inflate_stroke(circle_stroke(612, 300, 150), View{}, {});
  const Eigen::Vector3d c = centre_of_mass(b.mesh);
  const Eigen::Vector3d expected = View{}.canvas_to_world(612, 300);
  EXPECT_LT((c - expected).norm(), 0.01);
}

}  // namespace
}  // namespace inkshape::core
