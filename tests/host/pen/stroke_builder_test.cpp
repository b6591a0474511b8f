#include "inkshape/host/pen/stroke_builder.h"

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

using T = StrokeEvent::Type;

PenSample s(double x, bool in_range, bool contact, double t = 0) {
  PenSample p;
  p.x = x;
  p.y = 2 * x;
  p.in_range = in_range;
  p.contact = contact;
  p.pressure = contact ? 0.5 : 0;
  p.t = t;
  return p;
}

std::vector<T> types(const std::vector<StrokeEvent>& ev) {
  std::vector<T> out;
  for (const auto& e : ev) out.push_back(e.type);
  return out;
}

TEST(StrokeBuilder, BeganMovedEnded) {
  StrokeBuilder b;
  std::vector<StrokeEvent> ev;
  b.feed(s(0, true, false), ev);
  b.feed(s(1, true, true), ev);
  b.feed(s(2, true, true), ev);
  b.feed(s(3, true, true), ev);
  b.feed(s(4, true, false), ev);
  b.feed(s(5, false, false), ev);
  EXPECT_EQ(types(ev), (std::vector<T>{T::proximity_in, T::began, T::moved, T::moved, T::ended, T::proximity_out}));
  const core::Stroke& st = ev[4].stroke;
  ASSERT_EQ(st.points.size(), 3u);
  EXPECT_EQ(st.points.front().x, 1);
  EXPECT_EQ(st.points.back().x, 3);
  EXPECT_EQ(st.points.back().y, 6);
  EXPECT_TRUE(st.has_pressure);
}

TEST(StrokeBuilder, ProximityLostMidStrokeCancels) {
  StrokeBuilder b;
  std::vector<StrokeEvent> ev;
  b.feed(s(1, true, true), ev);
  b.feed(s(2, true, true), ev);
  b.feed(s(3, false, false), ev);
  EXPECT_EQ(types(ev), (std::vector<T>{T::proximity_in, T::began, T::moved, T::cancelled, T::proximity_out}));
  EXPECT_EQ(ev[3].stroke.points.size(), 2u);  // what was drawn is handed over, not dropped
}

TEST(StrokeBuilder, DeviceLostMidStrokeCancelsAndStateResets) {
  StrokeBuilder b;
  std::vector<StrokeEvent> ev;
  b.feed(s(1, true, true), ev);
  b.device_lost(ev);
  EXPECT_EQ(types(ev), (std::vector<T>{T::proximity_in, T::began, T::cancelled, T::proximity_out}));
  EXPECT_FALSE(b.in_stroke());
  ev.clear();
  b.device_lost(ev);  // nothing more to say
  EXPECT_TRUE(ev.empty());
  b.feed(s(1, true, true), ev);
  EXPECT_EQ(types(ev), (std::vector<T>{T::proximity_in, T::began}));
}

TEST(StrokeBuilder, ButtonsAndToolChanges) {
  StrokeBuilder b;
  std::vector<StrokeEvent> ev;
  PenSample p = s(1, true, false);
  b.feed(p, ev);
  p.barrel = true;
  b.feed(p, ev);
  p.barrel = false;
  p.secondary_barrel = true;
  b.feed(p, ev);
  p.tool = core::Tool::eraser;
  p.contact = true;
  b.feed(p, ev);
  EXPECT_EQ(types(ev), (std::vector<T>{T::proximity_in, T::button_pressed, T::button_released, T::button_pressed,
                                       T::tool_changed, T::began}));
  EXPECT_EQ(ev[1].button, PenButton::barrel);
  EXPECT_EQ(ev[3].button, PenButton::secondary_barrel);
  EXPECT_EQ(ev[4].tool, core::Tool::eraser);
  EXPECT_EQ(ev[5].tool, core::Tool::eraser);
}

// libinput's rule: a button held as the pen leaves is released, with its own event, before
// proximity out; a new proximity starts with every button up.
TEST(StrokeBuilder, ProximityOutReleasesHeldButtons) {
  StrokeBuilder b;
  std::vector<StrokeEvent> ev;
  PenSample p = s(1, true, false);
  p.barrel = p.secondary_barrel = true;
  b.feed(p, ev);
  b.feed(s(1, false, false), ev);
  EXPECT_EQ(types(ev), (std::vector<T>{T::proximity_in, T::button_pressed, T::button_pressed, T::button_released,
                                       T::button_released, T::proximity_out}));
  EXPECT_EQ(ev[3].button, PenButton::barrel);
  EXPECT_EQ(ev[4].button, PenButton::secondary_barrel);
  ev.clear();
  b.feed(p, ev);  // back, still holding both: pressed again, not silently down
  EXPECT_EQ(types(ev), (std::vector<T>{T::proximity_in, T::button_pressed, T::button_pressed}));
}

TEST(StrokeBuilder, DeviceLostReleasesHeldButtonsAfterCancelling) {
  StrokeBuilder b;
  std::vector<StrokeEvent> ev;
  PenSample p = s(1, true, true);
  p.barrel = true;
  b.feed(p, ev);
  ev.clear();
  b.device_lost(ev);
  EXPECT_EQ(types(ev), (std::vector<T>{T::cancelled, T::button_released, T::proximity_out}));
  ev.clear();
  b.device_lost(ev);  // nothing left to release
  EXPECT_TRUE(ev.empty());
}

TEST(StrokeBuilder, ToolChangeMidStrokeEndsTheStroke) {
  StrokeBuilder b;
  std::vector<StrokeEvent> ev;
  b.feed(s(1, true, true), ev);
  PenSample p = s(2, true, true);
  p.tool = core::Tool::eraser;
  b.feed(p, ev);
  EXPECT_EQ(types(ev), (std::vector<T>{T::proximity_in, T::began, T::ended, T::tool_changed, T::began}));
  EXPECT_EQ(ev[2].stroke.tool, core::Tool::pen);
}

}  // namespace
}  // namespace inkshape::host
