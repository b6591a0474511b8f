#include "inkshape/host/daemon/contour_tool.h"

#include <gtest/gtest.h>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/control_points.h"

#include "fake_tool_context.h"

namespace inkshape::host {
namespace {

using namespace std::chrono_literals;

// The bean drawn: its contour strokes are in the session, nothing is built yet.
void draw(ContourTool& tool, const std::string& sketch) {
  for (const core::Stroke& s : test::sketch_strokes(sketch)) tool.gesture(gesture::Draw{s});
}

TEST(ContourTool, TheDrawingInProgressShowsWithItsHiddenContoursOnceUntilItChanges) {
  test::FakeToolContext context(core::Mode::contour);
  ContourTool tool(context);
  draw(tool, "bean");
  EXPECT_EQ(context.applied, (std::vector<std::string>{"contour_stroke"}));
  tool.publish_overlay();
  ASSERT_EQ(context.overlays.size(), 1u);
  EXPECT_TRUE(test::has_label(context.overlays[0], 0));  // the drawn contour
  EXPECT_TRUE(test::has_label(context.overlays[0], 1) || test::has_label(context.overlays[0], 2));  // hidden ones
  EXPECT_EQ(context.overlay_by[0], &tool);
  tool.publish_overlay();
  EXPECT_EQ(context.overlays.size(), 1u);  // unchanged: not sent again
  tool.overlay_replaced();
  tool.publish_overlay();
  EXPECT_EQ(context.overlays.size(), 2u);
}

TEST(ContourTool, CompleteBuildsTheSurfaceOncePerDrawingThenShowsItsHandles) {
  test::FakeToolContext context(core::Mode::contour);
  ContourTool tool(context);
  tool.complete_command();
  EXPECT_TRUE(context.said("nothing to complete: draw contours first"));
  draw(tool, "bean");
  tool.gesture(gesture::Complete{});
  EXPECT_EQ(context.applied.back(), "complete");
  ASSERT_EQ(context.session().scene().size(), 1u);
  tool.complete_drawing();  // nothing in progress now
  EXPECT_EQ(context.applied.size(), 2u);
  tool.publish_overlay();
  ASSERT_FALSE(context.overlays.empty());
  EXPECT_TRUE(test::has_label(context.overlays.back(), 4));  // the control points' squares
}

TEST(ContourTool, TheDrawingCompletesWhenThePenHasBeenAwayLongEnough) {
  test::FakeToolContext context(core::Mode::contour);
  ContourTool tool(context);
  draw(tool, "bean");
  EXPECT_FALSE(tool.complete_if_pen_away(500ms, 1.5));
  EXPECT_FALSE(tool.complete_if_pen_away(5s, 0));  // 0: only by a button
  EXPECT_TRUE(tool.complete_if_pen_away(2s, 1.5));
  EXPECT_EQ(context.session().scene().size(), 1u);
}

TEST(ContourTool, AViewerDragsAHandleWithPreviewsAndTheReleaseIsOneMove) {
  test::FakeToolContext context(core::Mode::contour);
  ContourTool tool(context);
  draw(tool, "bean");
  tool.complete_drawing();
  const core::FiguralCompletion f = core::complete_figure(core::parse_sketch_json(inkshape::test::read_file("sketches/bean.json")));
  const core::ControlPointMove h = core::movable_control_points(f.configurations.at(0)).at(0);
  const auto x0 = static_cast<float>(h.position.x()), y0 = static_cast<float>(h.position.y());
  using S = protocol::HandleDrag::State;
  tool.viewer_drag({x0 + 1, y0 + 1, x0 + 3, y0 + 2, S::moving});
  EXPECT_TRUE(tool.dragging());
  ASSERT_EQ(context.previews.size(), 1u);
  EXPECT_GT(context.previews[0].second, 100u);
  const std::size_t applied = context.applied.size();
  tool.viewer_drag({x0 + 1, y0 + 1, x0 + 4, y0 + 2, S::released});
  EXPECT_FALSE(tool.dragging());
  ASSERT_EQ(context.applied.size(), applied + 1);
  EXPECT_EQ(context.applied.back(), "move_control_point");
  tool.viewer_drag({5, 5, 20, 20, S::released});  // far from every handle
  EXPECT_TRUE(context.said("no handle of the selected contour surface at (5, 5)"));
}

TEST(ContourTool, ACancelledDragLeavesTheSessionAsItWas) {
  test::FakeToolContext context(core::Mode::contour);
  ContourTool tool(context);
  draw(tool, "bean");
  tool.complete_drawing();
  const core::FiguralCompletion f = core::complete_figure(core::parse_sketch_json(inkshape::test::read_file("sketches/bean.json")));
  const Eigen::Vector2d at = core::movable_control_points(f.configurations.at(0)).at(0).position;
  ASSERT_TRUE(tool.drag_handle(at, at + Eigen::Vector2d(3, 0), ContourTool::DragPhase::moving));
  const std::size_t applied = context.applied.size();
  tool.end_drag(false);
  EXPECT_FALSE(tool.dragging());
  EXPECT_EQ(context.applied.size(), applied);
}

TEST(ContourTool, AlternativesNeedASelectedContourSurface) {
  test::FakeToolContext context(core::Mode::contour);
  ContourTool tool(context);
  tool.choose_alternative("next");
  EXPECT_TRUE(context.said("select a contour surface to choose its alternative"));
  draw(tool, "cross");  // two completions
  tool.complete_drawing();
  tool.choose_alternative("2");
  EXPECT_EQ(context.applied.back(), "choose_alternative");
  const core::PartId id = context.session().selected();
  EXPECT_EQ(context.session().scene().part(id).contour()->alternative, 1);
  tool.choose_alternative("next");  // past the last: back to the best
  EXPECT_EQ(context.session().scene().part(id).contour()->alternative, 0);
}

}  // namespace
}  // namespace inkshape::host
