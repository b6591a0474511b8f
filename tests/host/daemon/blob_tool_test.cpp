#include "inkshape/host/daemon/blob_tool.h"

#include <gtest/gtest.h>

#include "fake_tool_context.h"

namespace inkshape::host {
namespace {

TEST(BlobTool, ADrawnStrokeBecomesABlobAttachedToThePartItOverlaps) {
  test::FakeToolContext context;
  BlobTool tool(context);
  const auto strokes = test::sketch_strokes("two_blobs");
  tool.gesture(gesture::Draw{strokes.at(0)});
  tool.gesture(gesture::Draw{strokes.at(1)});
  EXPECT_EQ(context.applied, (std::vector<std::string>{"stroke", "stroke"}));
  const auto ids = context.session().scene().ids();
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(context.session().scene().part(ids[1]).parent, ids[0]);
  EXPECT_TRUE(context.overlays.empty());  // blobs mode has no overlay of its own
  EXPECT_EQ(tool.status_suffix(), "");
}

TEST(BlobTool, AStrokeThatMakesNoBlobIsRefusedAndTheToolGoesOn) {
  test::FakeToolContext context;
  BlobTool tool(context);
  core::Stroke dot;
  dot.points = {{100, 100}, {101, 100}};
  tool.gesture(gesture::Draw{dot});
  EXPECT_EQ(context.refused.size(), 1u);
  tool.gesture(gesture::Draw{test::sketch_strokes("circle").at(0)});
  EXPECT_EQ(context.session().scene().size(), 1u);
}

}  // namespace
}  // namespace inkshape::host
