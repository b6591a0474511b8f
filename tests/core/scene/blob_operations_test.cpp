#include "inkshape/core/scene/blob_operations.h"

#include <gtest/gtest.h>

#include "inkshape/core/sketch/errors.h"

#include "blob_fixtures.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;

// A stroke becomes a selected blob part attached to the part it overlaps (seed §4.3.1-4.3.2),
// and reports its stages.
TEST(BlobOperations, StrokeInflatesSelectsAndAttaches) {
  const BlobOptions blobs;
  const HierarchyOptions hierarchy;
  const BlobModelling m{blobs, hierarchy};
  SessionState s;
  OperationResult first, second;
  apply_operation(op::StrokeOp{circle_stroke(500, 400, 150)}, s, m, first);
  ASSERT_EQ(first.created.size(), 1u);
  EXPECT_EQ(s.selected, first.created[0]);
  EXPECT_EQ(first.parent.parent, kNoPart);
  EXPECT_EQ(first.stages.size(), 3u);
  apply_operation(op::StrokeOp{circle_stroke(600, 400, 40)}, s, m, second);  // inside the first
  ASSERT_EQ(second.created.size(), 1u);
  EXPECT_EQ(second.parent.parent, first.created[0]);
  EXPECT_EQ(s.scene.part(second.created[0]).parent, first.created[0]);
  EXPECT_NE(s.scene.part(second.created[0]).blob(), nullptr);
}

TEST(BlobOperations, MergeSelectsTheMergedPartAndReportsWhatItRemoved) {
  const BlobOptions blobs;
  const HierarchyOptions hierarchy;
  SessionState s;
  s.scene = session_of("two_blobs").scene();
  const std::vector<PartId> parts = s.scene.ids();
  OperationResult r;
  apply_operation(op::Merge{parts}, s, {blobs, hierarchy}, r);
  ASSERT_EQ(r.created.size(), 1u);
  EXPECT_EQ(r.removed, parts);
  EXPECT_EQ(s.selected, r.created[0]);
  EXPECT_EQ(s.scene.size(), 1u);
  EXPECT_THROW(apply_operation(op::Merge{{r.created[0], r.created[0]}}, s, {blobs, hierarchy}, r), InvalidOperation);
}

}  // namespace
}  // namespace inkshape::core
