#include "inkshape/host/pen/pen_gestures.h"

#include <gtest/gtest.h>

#include "inkshape/host/pen/stroke_builder.h"

namespace inkshape::host {
namespace {

StrokeEvent ended(std::vector<std::pair<double, double>> pts, core::Tool tool = core::Tool::pen) {
  StrokeEvent e;
  e.type = StrokeEvent::Type::ended;
  for (auto [x, y] : pts) e.stroke.points.push_back({x, y});
  e.stroke.tool = tool;
  return e;
}

StrokeEvent button(PenButton b, bool down) {
  StrokeEvent e;
  e.type = down ? StrokeEvent::Type::button_pressed : StrokeEvent::Type::button_released;
  e.button = b;
  return e;
}

TEST(PenGestures, TipDrawsEraserErasesBarrelDrags) {
  GestureMapper g;
  std::vector<Gesture> out;
  g.feed(ended({{10, 10}, {100, 10}, {100, 100}}), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<gesture::Draw>(out[0]));
  out.clear();
  g.feed(ended({{40, 50}, {45, 52}}, core::Tool::eraser), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(std::get<gesture::Erase>(out[0]).x, 40);
  out.clear();
  g.feed(button(PenButton::barrel, true), out);
  g.feed(ended({{10, 10}, {60, 30}}), out);
  g.feed(button(PenButton::barrel, false), out);
  ASSERT_EQ(out.size(), 1u);
  const auto& d = std::get<gesture::Drag>(out[0]);
  EXPECT_EQ(d.x1 - d.x0, 50);
  EXPECT_EQ(d.y1 - d.y0, 20);
}

StrokeEvent point_event(StrokeEvent::Type type, double x, double y) {
  StrokeEvent e;
  e.type = type;
  e.point.x = x;
  e.point.y = y;
  return e;
}

// A drag says where the tip is as it moves, from where it went down, then where it lifted; a
// stroke without the drag button says nothing until it ends.
TEST(PenGestures, ADragReportsEveryMoveFromWhereItBegan) {
  GestureMapper g;
  std::vector<Gesture> out;
  using T = StrokeEvent::Type;
  g.feed(point_event(T::began, 10, 10), out);
  g.feed(point_event(T::moved, 20, 15), out);
  EXPECT_TRUE(out.empty());
  g.feed(ended({{10, 10}, {20, 15}}), out);
  out.clear();
  g.feed(button(PenButton::barrel, true), out);
  g.feed(point_event(T::began, 10, 10), out);
  g.feed(point_event(T::moved, 20, 15), out);
  g.feed(point_event(T::moved, 30, 20), out);
  g.feed(ended({{10, 10}, {20, 15}, {30, 20}}), out);
  ASSERT_EQ(out.size(), 3u);
  const auto& m = std::get<gesture::DragMove>(out[1]);
  EXPECT_EQ(m.x0, 10);
  EXPECT_EQ(m.y0, 10);
  EXPECT_EQ(m.x, 30);
  EXPECT_EQ(m.y, 20);
  EXPECT_EQ(std::get<gesture::Drag>(out[2]).x1, 30);
  g.feed(button(PenButton::barrel, false), out);
  // The barrel pressed after the tip went down makes the rest of the stroke a drag, and the pen
  // leaving mid-drag cancels it.
  out.clear();
  g.feed(point_event(T::began, 10, 10), out);
  g.feed(button(PenButton::barrel, true), out);
  g.feed(point_event(T::moved, 20, 15), out);
  g.feed(button(PenButton::barrel, false), out);
  g.feed(point_event(T::cancelled, 20, 15), out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<gesture::DragMove>(out[0]));
  EXPECT_TRUE(std::holds_alternative<gesture::DragCancelled>(out[1]));
  out.clear();
  g.feed(ended({{10, 10}, {100, 10}}), out);  // the next stroke draws
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<gesture::Draw>(out[0]));
}

// The barrel held while the pen leaves: the builder's release ends the drag mode, so the next
// stroke draws.
TEST(PenGestures, LeavingWithTheBarrelHeldEndsTheDrag) {
  StrokeBuilder b;
  GestureMapper g;
  std::vector<StrokeEvent> ev;
  auto sample = [](double x, bool in_range, bool contact, bool barrel) {
    PenSample p;
    p.x = x;
    p.y = x;
    p.in_range = in_range;
    p.contact = contact;
    p.pressure = contact ? 0.5 : 0;
    p.barrel = barrel;
    return p;
  };
  b.feed(sample(10, true, false, true), ev);
  b.feed(sample(10, false, false, true), ev);  // leaves, button still held
  for (double x : {10.0, 60.0, 120.0}) b.feed(sample(x, true, true, false), ev);
  b.feed(sample(120, true, false, false), ev);
  std::vector<Gesture> out;
  for (const StrokeEvent& e : ev) g.feed(e, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<gesture::Draw>(out[0]));
}

TEST(PenGestures, ButtonClicksAndTaps) {
  GestureMapper g;
  std::vector<Gesture> out;
  g.feed(button(PenButton::secondary_barrel, true), out);
  g.feed(button(PenButton::secondary_barrel, false), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<gesture::Undo>(out[0]));
  out.clear();
  g.feed(ended({{10, 10}, {11, 11}}), out);  // a tap: where it touched, not a drawing
  ASSERT_EQ(out.size(), 1u);
  ASSERT_TRUE(std::holds_alternative<gesture::Tap>(out[0]));
  EXPECT_EQ(std::get<gesture::Tap>(out[0]).x, 10);
  EXPECT_EQ(std::get<gesture::Tap>(out[0]).y, 10);
  out.clear();
  // Configured otherwise: the barrel switches mode, nothing drags.
  GestureMapper k({.barrel = ButtonAction::next_mode, .secondary_barrel = ButtonAction::redo});
  k.feed(button(PenButton::barrel, true), out);
  k.feed(ended({{10, 10}, {100, 10}, {100, 100}}), out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<gesture::NextMode>(out[0]));
  EXPECT_TRUE(std::holds_alternative<gesture::Draw>(out[1]));
  EXPECT_EQ(parse_button_action("redo"), ButtonAction::redo);
  EXPECT_FALSE(parse_button_action("fly"));
  // Contour mode's button: complete the drawing now.
  out.clear();
  GestureMapper c({.barrel = ButtonAction::drag, .secondary_barrel = *parse_button_action("complete")});
  c.feed(button(PenButton::secondary_barrel, true), out);
  c.feed(button(PenButton::secondary_barrel, false), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<gesture::Complete>(out[0]));
  // ... and cycle the selected surface's completions.
  out.clear();
  GestureMapper a({.barrel = ButtonAction::drag, .secondary_barrel = *parse_button_action("next_alternative")});
  a.feed(button(PenButton::secondary_barrel, true), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<gesture::NextAlternative>(out[0]));
}

}  // namespace
}  // namespace inkshape::host
