#include "inkshape/host/daemon/mode_tool.h"

#include <gtest/gtest.h>

#include "inkshape/host/daemon/blob_tool.h"

#include "fake_tool_context.h"

namespace inkshape::host {
namespace {

// What every mode does alike, through the blobs tool (it adds only the drawn stroke).
TEST(ModeTool, TheEraserDeletesThePartUnderItAndMissesElsewhere) {
  test::FakeToolContext context;
  BlobTool tool(context);
  tool.gesture(gesture::Draw{test::sketch_strokes("circle").at(0)});
  ASSERT_EQ(context.session().scene().size(), 1u);
  tool.gesture(gesture::Erase{5, 5});  // a corner of the canvas: nothing there
  EXPECT_EQ(context.session().scene().size(), 1u);
  tool.gesture(gesture::Erase{512, 384});
  EXPECT_EQ(context.session().scene().size(), 0u);
  EXPECT_EQ(context.applied, (std::vector<std::string>{"stroke", "delete"}));
}

TEST(ModeTool, ABarrelDragMovesThePartItBeganOn) {
  test::FakeToolContext context;
  BlobTool tool(context);
  tool.gesture(gesture::Draw{test::sketch_strokes("circle").at(0)});
  const core::PartId id = context.session().scene().ids().front();
  const Eigen::Vector3d before = context.session().scene().world_transform(id).translation();
  tool.gesture(gesture::Drag{512, 384, 612, 384});
  ASSERT_EQ(context.applied.back(), "translate");
  const Eigen::Vector3d moved = context.session().scene().world_transform(id).translation() - before;
  EXPECT_NEAR(moved.x(), 100 * 6.0 / 1024, 1e-9);  // docs/coordinates.md: 6 world units per canvas width
  EXPECT_NEAR(moved.y(), 0, 1e-9);
  tool.gesture(gesture::Drag{5, 5, 100, 100});  // begun off every part
  EXPECT_EQ(context.applied.size(), 2u);
}

TEST(ModeTool, CompleteMergesTheSelectedBlobWithItsParentAndSaysWhenItCannot) {
  test::FakeToolContext context;
  BlobTool tool(context);
  tool.gesture(gesture::Complete{});
  EXPECT_TRUE(context.said("select a curve or a blob to complete"));
  const auto strokes = test::sketch_strokes("two_blobs");
  tool.gesture(gesture::Draw{strokes.at(0)});
  tool.gesture(gesture::Complete{});
  EXPECT_TRUE(context.said("has no parent to merge with"));
  tool.gesture(gesture::Draw{strokes.at(1)});
  ASSERT_NE(context.session().scene().part(context.session().selected()).parent, core::kNoPart);
  tool.gesture(gesture::Complete{});
  EXPECT_EQ(context.applied.back(), "merge");
  EXPECT_EQ(context.session().scene().size(), 1u);
  EXPECT_GE(context.view_syncs, 1);  // a merge attaches by what the view sees
}

TEST(ModeTool, TheNextModeCyclesBlobsContourCurves) {
  EXPECT_EQ(next_mode(core::Mode::blobs), core::Mode::contour);
  EXPECT_EQ(next_mode(core::Mode::contour), core::Mode::curves);
  EXPECT_EQ(next_mode(core::Mode::curves), core::Mode::blobs);
}

}  // namespace
}  // namespace inkshape::host
