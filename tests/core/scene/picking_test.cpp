#include "inkshape/core/scene/picking.h"

#include <gtest/gtest.h>

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

TEST(Picking, TheFrontPartUnderThePenAndNothingElsewhere) {
  const View view{};
  Scene scene;
  const PartId back = add_blob(scene, inflate_stroke(circle_stroke(500, 400, 150), view, {}), view, "back");
  const PartId front = add_blob(scene, inflate_stroke(circle_stroke(560, 400, 60), view, {}), view, "front");
  scene.set_world_transform(front, Eigen::Translation3d(0, 0, 1.0) * scene.world_transform(front));  // toward the eye
  EXPECT_EQ(part_at(scene, view, 560, 400), front);
  EXPECT_EQ(part_at(scene, view, 400, 400), back);
  EXPECT_EQ(part_at(scene, view, 50, 50), kNoPart);
  // Moved parts are picked where they are now.
  scene.set_world_transform(back, Eigen::Translation3d(-2.0, 0, 0) * scene.world_transform(back));
  EXPECT_EQ(part_at(scene, view, 400, 400), kNoPart);
}

}  // namespace
}  // namespace inkshape::core
