#include "inkshape/core/scene/scene_operations.h"

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

SessionState two_blobs() {
  SessionState s;
  s.scene = session_of("two_blobs").scene();
  return s;
}

TEST(SceneOperations, ViewMustBeARotation) {
  SessionState s;
  OperationResult r;
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(0, 0) = -1;
  EXPECT_THROW(apply_operation(op::ViewOp{mirror}, s, r), InvalidInput);
  EXPECT_THROW(apply_operation(op::ViewOp{2.0 * Eigen::Matrix3d::Identity()}, s, r), InvalidInput);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  apply_operation(op::ViewOp{turn}, s, r);
  EXPECT_TRUE(s.view.rotation.isApprox(turn));
}

TEST(SceneOperations, TranslateMovesTheSelectedPartInTheViewPlane) {
  SessionState s = two_blobs();
  OperationResult r;
  const PartId id = s.scene.ids().front();
  apply_operation(op::Select{id}, s, r);
  const Eigen::Vector3d before = s.scene.world_transform(id).translation();
  apply_operation(op::Translate{kNoPart, 100, 0, false, {0, 0}}, s, r);
  // 100 canvas px is 100 * 6 / 1024 world units to the right.
  EXPECT_TRUE((s.scene.world_transform(id).translation() - before).isApprox(Eigen::Vector3d(600.0 / 1024, 0, 0)));
  EXPECT_THROW(apply_operation(op::Translate{id, std::nan(""), 0, false, {0, 0}}, s, r), InvalidInput);
}

TEST(SceneOperations, DeleteReportsTheRemovedPartAndClearsItsSelection) {
  SessionState s = two_blobs();
  OperationResult r;
  const PartId id = s.scene.ids().back();
  s.selected = id;
  apply_operation(op::Delete{kNoPart}, s, r);
  EXPECT_FALSE(s.scene.contains(id));
  EXPECT_EQ(r.removed, std::vector<PartId>{id});
  EXPECT_EQ(s.selected, kNoPart);
  EXPECT_THROW(apply_operation(op::Select{id}, s, r), InvalidOperation);
}

}  // namespace
}  // namespace inkshape::core
