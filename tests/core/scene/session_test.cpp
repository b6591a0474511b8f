#include "inkshape/core/scene/session.h"

#include <map>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// Every kind of operation, each followed by an undo that must restore the scene exactly, and a
// redo that must give the same scene as applying it.
TEST(Session, UndoAfterEveryOperationRestoresThePreviousSceneExactly) {
  Session s = session_of("animal_blobs");
  const PartId body = s.scene().ids()[0];
  const PartId leg = s.scene().ids()[1];
  const PartId head = s.scene().ids()[5];
  std::vector<Operation> ops = {
      op::Select{leg},
      op::Translate{kNoPart, 12, -5, false, {0, 0}},
      op::Translate{leg, 20, -15, true, {400, 500}},
      op::Rotate{leg, Eigen::Vector3d::UnitZ(), 15, Pivot::parent_intersection},
      op::Rotate{body, Eigen::Vector3d::UnitY(), 10, Pivot::centre_of_mass},
      op::Translate{leg, 0, 40, true, {330, 520}},
      op::Symmetrize{body},
      op::ViewOp{Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix()},
      op::ViewOp{Eigen::Matrix3d::Identity()},
      op::Merge{{body, leg}},
      op::Delete{head},
      op::StrokeOp{circle_stroke(900, 150, 50)},
  };
  for (const Operation& o : ops) {
    const Scene before = s.scene();
    const View view_before = s.view();
    s.apply(o);
    const Scene after = s.scene();
    s.apply(op::Undo{});
    EXPECT_EQ(s.scene(), before) << operation_name(o);
    EXPECT_EQ(s.view().rotation, view_before.rotation) << operation_name(o);
    s.apply(op::Redo{});
    EXPECT_EQ(s.scene(), after) << operation_name(o);
  }
}

TEST(Session, AFailingOperationChangesNothing) {
  Session s = session_of("two_blobs");
  const Scene before = s.scene();
  const std::size_t log = s.log().size();
  EXPECT_THROW(s.apply(op::StrokeOp{line_stroke({{10, 10}, {500, 10}})}), InvalidInput);
  EXPECT_THROW(s.apply(op::StrokeOp{circle_stroke(300, 300, 1.0, 16)}), InvalidInput);  // 2 px: no part
  EXPECT_THROW(s.apply(op::Merge{{1, 1}}), InvalidOperation);
  EXPECT_THROW(s.apply(op::Delete{42}), InvalidOperation);
  EXPECT_THROW(s.apply(op::Oversketch{1, line_stroke({{1000, 10}, {1010, 20}})}), InvalidOperation);
  EXPECT_THROW(s.apply(op::Redo{}), InvalidOperation);
  EXPECT_EQ(s.scene(), before);
  EXPECT_EQ(s.log().size(), log);
  Session fresh;
  EXPECT_THROW(fresh.apply(op::Undo{}), InvalidOperation);
}

TEST(Session, ANewOperationDropsTheRedoHistory) {
  Session s = session_of("two_blobs");
  s.apply(op::Delete{1});
  s.apply(op::Undo{});
  EXPECT_TRUE(s.can_redo());
  s.apply(op::Select{2});
  EXPECT_FALSE(s.can_redo());
}

// Undo states share the parts an operation did not change (docs/architecture.md, "Undo"): a
// translate keeps every shape, a merge makes one new shape and keeps the others, and undo brings
// back the very shapes of before.
TEST(Session, UndoStatesShareTheShapesOfUnchangedParts) {
  Session s = session_of("animal_blobs");
  std::map<PartId, const PartShape*> before;
  for (PartId id : s.scene().ids()) before[id] = s.scene().part(id).shape.get();
  const PartId body = s.scene().ids()[0], leg = s.scene().ids()[1];
  for (int i = 0; i < 50; ++i) s.apply(op::Translate{leg, 1.0, 0.5, false, {0, 0}});
  for (PartId id : s.scene().ids()) EXPECT_EQ(s.scene().part(id).shape.get(), before[id]) << "part " << id;
  const OperationResult merged = s.apply(op::Merge{{body, leg}});
  ASSERT_EQ(merged.created.size(), 1u);
  for (PartId id : s.scene().ids()) {
    if (id != merged.created[0]) {
      EXPECT_EQ(s.scene().part(id).shape.get(), before[id]) << "part " << id;
    }
  }
  s.apply(op::Undo{});
  EXPECT_EQ(s.scene().part(body).shape.get(), before[body]);
  EXPECT_EQ(s.scene().part(leg).shape.get(), before[leg]);
}

}  // namespace
}  // namespace inkshape::core
