#include "inkshape/host/daemon/curve_pen.h"

#include <gtest/gtest.h>

#include "inkshape/core/curves/redraw.h"
#include "inkshape/core/scene/curve_operations.h"
#include "inkshape/core/scene/curve_parts.h"

#include "core/curves/curve_fixtures.h"
#include "core/hand_drawn.h"

namespace inkshape::host {
namespace {

namespace fx = core::test_fixtures;

/// A scene with the cord drawn as a curve from the front view (part 1).
core::Scene cord_scene() {
  core::Scene scene;
  const auto stroke = fx::drawn(fx::sampled(fx::cord, 60), fx::camera(0));
  core::add_curve(scene, fx::on_view_plane(stroke, fx::camera(0)), std::vector<double>(stroke.size(), 1), fx::camera(0),
                  "curve1");
  return scene;
}

TEST(CurvePen, ATapNearTheCurveTakesItsNearestPointAndOnlyNearIt) {
  const core::Scene scene = cord_scene();
  const core::Camera c = fx::camera(0);
  const Eigen::Vector2d p10 = c.project(core::world_curve(scene, 1)[10]).head<2>();
  const auto at = curve_point_at(scene, core::kNoPart, c, p10 + Eigen::Vector2d(3, -4));
  ASSERT_TRUE(at);
  EXPECT_EQ(*at, (CurvePoint{1, 10}));
  EXPECT_FALSE(curve_point_at(scene, core::kNoPart, c, p10 + Eigen::Vector2d(0, kCurvePickRadius + 30)));
}

// seed §5.1.2-5.1.3: what the next stroke does follows the state of the curve and the view.
TEST(CurvePen, TheNextStrokeIsABackboneARedrawOrASection) {
  const core::Scene scene = cord_scene();
  using K = NextCurveStroke::Kind;
  EXPECT_EQ(next_curve_stroke(scene, core::kNoPart, fx::camera(40), std::nullopt).kind, K::backbone);
  // The selected curve in the view it was drawn in, or one turned too little: a new curve.
  const NextCurveStroke same = next_curve_stroke(scene, 1, fx::camera(0), std::nullopt);
  EXPECT_EQ(same.kind, K::backbone);
  EXPECT_EQ(describe(same), "next stroke: a new curve; turn the view further to redraw curve 1");
  const NextCurveStroke near = next_curve_stroke(scene, 1, fx::camera(5), std::nullopt);
  EXPECT_EQ(near.kind, K::backbone);
  EXPECT_NE(describe(near).find("turn the view further to redraw curve 1 (from here it would be off by"),
            std::string::npos);
  // Turned far enough about either axis: a redraw.
  const NextCurveStroke redraw = next_curve_stroke(scene, 1, fx::camera(0, 40), std::nullopt);
  EXPECT_EQ(redraw.kind, K::redraw);
  EXPECT_EQ(redraw.on.part, 1u);
  EXPECT_EQ(describe(redraw), "next stroke: redraw curve 1 along its epipolar lines");
  EXPECT_EQ(next_curve_stroke(scene, 1, fx::camera(90), std::nullopt).kind, K::redraw);
  // A tap picked a point: a section there, whatever the view.
  const NextCurveStroke section = next_curve_stroke(scene, 1, fx::camera(90), CurvePoint{1, 7});
  EXPECT_EQ(section.kind, K::cross_section);
  EXPECT_EQ(describe(section), "next stroke: a cross-section of curve 1 at point 8");
  EXPECT_EQ(next_curve_stroke(scene, 1, fx::camera(0), CurvePoint{9, 7}).kind, K::backbone);  // no such curve
  EXPECT_NEAR(degrees_between(fx::camera(0), fx::camera(30, 40)),
              std::acos(std::cos(M_PI / 6) * std::cos(2 * M_PI / 9)) * 180 / M_PI, 1e-9);
}

// Where the status line first offers a redraw as the view turns, a hand's redraw from there (drawn
// a few percent too large or small, a few pixels off, wobbling: tests/core/hand_drawn.h) comes back
// within 2 % of the cord's length; a degree nearer, the offer is withheld.
TEST(CurvePen, ARedrawIsOfferedFromWhereAHandsRedrawComesOutRight) {
  const core::Scene scene = cord_scene();
  int first_offer = 0;
  for (int yaw = 1; yaw <= 60 && first_offer == 0; ++yaw)
    if (next_curve_stroke(scene, 1, fx::camera(yaw), std::nullopt).kind == NextCurveStroke::Kind::redraw)
      first_offer = yaw;
  ASSERT_GT(first_offer, 5);
  ASSERT_LT(first_offer, 30);
  EXPECT_GT(next_curve_stroke(scene, 1, fx::camera(first_offer - 1), std::nullopt).expected_error, kRedrawMaxExpectedError);
  const std::vector<Eigen::Vector3d> truth = fx::sampled(fx::cord, 60);
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    const core::Camera view = fx::camera(first_offer);
    const core::RedrawnCurve r = core::redraw_curve(core::world_curve(scene, 1), fx::camera(0), view,
                                                    core::test_hand::hand_redrawn(fx::drawn(truth, view), seed));
    EXPECT_LT(fx::mean_distance(r.points, truth) / fx::length(truth), 0.02) << "seed " << seed;
  }
}

TEST(CurvePen, StrokesAndDragsBecomeTheirOperations) {
  const core::Stroke s{{{1, 2}, {30, 40}}};
  EXPECT_TRUE(std::holds_alternative<core::op::CurveStroke>(curve_stroke_operation({}, s)));
  const auto r = curve_stroke_operation({NextCurveStroke::Kind::redraw, {3, 0}}, s);
  ASSERT_TRUE(std::holds_alternative<core::op::Redraw>(r));
  EXPECT_EQ(std::get<core::op::Redraw>(r).part, 3u);
  EXPECT_EQ(std::get<core::op::Redraw>(r).stroke, s);
  const auto x = curve_stroke_operation({NextCurveStroke::Kind::cross_section, {3, 5}}, s);
  ASSERT_TRUE(std::holds_alternative<core::op::CrossSectionOp>(x));
  EXPECT_EQ(std::get<core::op::CrossSectionOp>(x).point, 5);

  core::Session session;
  session.apply(core::op::ModeOp{core::Mode::curves});
  session.apply(core::op::CurveStroke{core::Stroke{{{300, 300}, {400, 320}, {500, 300}, {600, 330}}}});
  const Eigen::Vector2d to(420, 250);
  const auto shear = curve_drag_operation(session, {1, 2}, to);
  ASSERT_TRUE(std::holds_alternative<core::op::Shear>(shear));  // an interior point
  EXPECT_EQ(std::get<core::op::Shear>(shear).to, to);
  const int last = static_cast<int>(core::curve_payload(session.scene(), 1).points.size()) - 1;
  for (int end : {0, last}) {
    const auto move = curve_drag_operation(session, {1, end}, to);
    ASSERT_TRUE(std::holds_alternative<core::op::MovePoint>(move));
    EXPECT_EQ(std::get<core::op::MovePoint>(move).point, end);
    EXPECT_EQ(std::get<core::op::MovePoint>(move).last, -1);
  }
}

// The drag's preview is the edit the release makes (seed §5.1.2): the dragged point goes where the
// pen is in the turned view, and no point moves in the view the curve was drawn in.
TEST(CurvePen, ADraggedCurveFollowsThePenAlongItsSightLines) {
  const core::Scene scene = cord_scene();
  const std::vector<Eigen::Vector3d> world = core::world_curve(scene, 1);
  const core::Camera front = fx::camera(0), turned = fx::camera(0, 50);
  for (int i : {0, 25, static_cast<int>(world.size()) - 1}) {
    const Eigen::Vector2d to = turned.project(world[static_cast<std::size_t>(i)]).head<2>() + Eigen::Vector2d(0, -30);
    const std::vector<Eigen::Vector3d> moved = dragged_curve(scene, {1, i}, turned, to);
    ASSERT_EQ(moved.size(), world.size());
    EXPECT_LT((turned.project(moved[static_cast<std::size_t>(i)]).head<2>() - to).norm(), 1e-6) << i;
    double still = 0;
    for (std::size_t k = 0; k < world.size(); ++k)
      still = std::max(still, (front.project(moved[k]) - front.project(world[k])).head<2>().norm());
    EXPECT_LT(still, 1e-6) << i;
  }
  EXPECT_THROW(dragged_curve(scene, {1, 25}, front, {500, 300}), std::exception);  // no lines to move along
}

}  // namespace
}  // namespace inkshape::host
