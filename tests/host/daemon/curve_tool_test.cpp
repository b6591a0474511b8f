#include "inkshape/host/daemon/curve_tool.h"

#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/scene/curve_parts.h"

#include "fake_tool_context.h"

namespace inkshape::host {
namespace {

// A tail backbone across the canvas, as live_curves.sh draws it.
core::Stroke tail() {
  core::Stroke s;
  for (int k = 0; k <= 60; ++k)
    s.points.push_back({530 + 300.0 * k / 60, 384 - 30 * std::sin(2 * M_PI * k / 60)});
  return s;
}

core::Camera turned(const core::Camera& base, double degrees) {
  core::Camera c = base;
  c.view.rotation = Eigen::AngleAxisd(degrees * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return c;
}

TEST(CurveTool, AStrokeIsANewCurveThenARedrawOnceTheViewHasTurned) {
  test::FakeToolContext context(core::Mode::curves);
  CurveTool tool(context);
  EXPECT_EQ(tool.status_suffix(), "; next stroke: a new curve");
  tool.gesture(gesture::Draw{tail()});
  EXPECT_EQ(context.applied.back(), "curve");
  EXPECT_NE(tool.status_suffix().find("turn the view further to redraw curve"), std::string::npos);
  context.camera_ = turned(context.session().camera(), 60);
  EXPECT_NE(tool.status_suffix().find("next stroke: redraw curve"), std::string::npos);
}

TEST(CurveTool, TheOverlayIsSentWhenItChangesAndAgainAfterAnotherReplacedIt) {
  test::FakeToolContext context(core::Mode::curves);
  CurveTool tool(context);
  tool.gesture(gesture::Draw{tail()});
  context.camera_ = turned(context.session().camera(), 60);
  tool.publish_overlay();
  ASSERT_EQ(context.overlays.size(), 1u);
  EXPECT_TRUE(test::has_label(context.overlays[0], 5));  // the curve as this view sees it
  EXPECT_TRUE(test::has_label(context.overlays[0], 6));  // its epipolar lines
  tool.publish_overlay();
  EXPECT_EQ(context.overlays.size(), 1u);
  tool.overlay_replaced();
  tool.publish_overlay();
  EXPECT_EQ(context.overlays.size(), 2u);
}

TEST(CurveTool, ATapOnTheCurvePicksTheSectionPointUntilAnUndoForgetsIt) {
  test::FakeToolContext context(core::Mode::curves);
  CurveTool tool(context);
  const core::Stroke s = tail();
  tool.gesture(gesture::Draw{s});
  tool.gesture(gesture::Tap{s.points[0].x, s.points[0].y});
  EXPECT_TRUE(context.said("turn the view to face the square, then draw the section"));
  EXPECT_NE(tool.status_suffix().find("a cross-section of curve"), std::string::npos);
  tool.publish_overlay();
  ASSERT_FALSE(context.overlays.empty());
  EXPECT_TRUE(test::has_label(context.overlays.back(), 7));  // the section's square
  tool.forget_picks();
  EXPECT_EQ(tool.status_suffix().find("cross-section"), std::string::npos);
  tool.gesture(gesture::Tap{5, 5});  // off every curve: selects nothing
  EXPECT_EQ(context.applied.back(), "select");
  EXPECT_EQ(context.session().selected(), core::kNoPart);
}

TEST(CurveTool, ABarrelDragOnTheCurveShowsAsThePenMovesAndTheLiftIsOneEdit) {
  test::FakeToolContext context(core::Mode::curves);
  CurveTool tool(context);
  tool.gesture(gesture::Draw{tail()});
  context.camera_ = turned(context.session().camera(), 40);  // a shear moves points along the drawn view's lines
  const Eigen::Vector3d p = core::world_curve(context.session().scene(), context.session().selected()).at(20);
  const Eigen::Vector2d from = context.camera().project(p).head<2>();
  tool.gesture(gesture::DragMove{from.x(), from.y(), from.x(), from.y() - 20});
  ASSERT_EQ(context.overlays.size(), 1u);  // the preview
  EXPECT_TRUE(test::has_label(context.overlays[0], 6));  // with the lines it moves along
  tool.publish_overlay();
  EXPECT_EQ(context.overlays.size(), 1u);  // the preview stays while the drag goes on
  context.sync_view();  // the daemon does, before a drag's lift
  tool.gesture(gesture::Drag{from.x(), from.y(), from.x(), from.y() - 30});
  EXPECT_EQ(context.applied.back(), "shear");
  tool.gesture(gesture::Drag{5, 5, 50, 50});  // begun off every curve and part: nothing
  EXPECT_EQ(context.applied.back(), "shear");
}

TEST(CurveTool, AResetForgetsTheTapAndTheDrag) {
  test::FakeToolContext context(core::Mode::curves);
  CurveTool tool(context);
  const core::Stroke s = tail();
  tool.gesture(gesture::Draw{s});
  tool.gesture(gesture::Tap{s.points[0].x, s.points[0].y});
  tool.reset();
  EXPECT_EQ(tool.status_suffix().find("cross-section"), std::string::npos);
}

}  // namespace
}  // namespace inkshape::host
