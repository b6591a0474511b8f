#include "inkshape/host/evdev/evdev_pen_state.h"

#include <linux/input-event-codes.h>
#include <vector>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

EvdevDevice pen_with_tools() {
  EvdevDevice d;
  d.x = EvdevAxis{0, 1000, 10, 0};
  d.y = EvdevAxis{0, 800, 10, 0};
  d.pressure = EvdevAxis{0, 2047, 0, 0};
  d.keys = {BTN_TOOL_PEN, BTN_TOOL_RUBBER, BTN_TOUCH, BTN_STYLUS, BTN_STYLUS2};
  return d;
}

/// Feeds (type, code, value) events; the time is the index of the event in milliseconds.
std::vector<EvdevPenFrame> feed(EvdevPenState& s, const std::vector<std::array<int, 3>>& events) {
  std::vector<EvdevPenFrame> out;
  std::int64_t t = 0;
  for (const auto& [type, code, value] : events)
    s.feed({t += 1000, static_cast<std::uint16_t>(type), static_cast<std::uint16_t>(code), value, 0}, out);
  return out;
}

constexpr std::array<int, 3> kSyn{EV_SYN, SYN_REPORT, 0};

TEST(EvdevPenState, AToolIsInProximityFromItsPressToItsRelease) {
  EvdevPenState s(pen_with_tools());
  const auto frames = feed(s, {{EV_ABS, ABS_X, 10},
                               kSyn,  // before proximity: not pen data
                               {EV_KEY, BTN_TOOL_PEN, 1},
                               {EV_ABS, ABS_X, 20},
                               {EV_ABS, ABS_Y, 30},
                               kSyn,
                               {EV_KEY, BTN_TOUCH, 1},
                               {EV_ABS, ABS_PRESSURE, 900},
                               kSyn,
                               {EV_KEY, BTN_TOUCH, 0},
                               {EV_ABS, ABS_PRESSURE, 0},
                               kSyn,
                               {EV_KEY, BTN_TOOL_PEN, 0},
                               kSyn,
                               kSyn});
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_TRUE(frames[0].in_range);
  EXPECT_EQ(frames[0].x, 20);
  EXPECT_EQ(frames[0].y, 30);
  EXPECT_FALSE(frames[0].touch);
  EXPECT_TRUE(frames[1].touch);
  EXPECT_EQ(frames[1].pressure, 900);
  EXPECT_FALSE(frames[2].touch);
  EXPECT_FALSE(frames[3].in_range);
  EXPECT_FALSE(frames[3].rubber);
  EXPECT_FALSE(s.in_proximity());
}

TEST(EvdevPenState, ANodeWithoutToolKeysIsInProximityWheneverItReports) {
  EvdevDevice d = pen_with_tools();
  d.keys = {};  // DIGImend's evdev-dump of the KYE G-Pen 560 has no tool events at all
  EvdevPenState s(d);
  const auto frames = feed(s, {{EV_ABS, ABS_X, 5}, kSyn, {EV_ABS, ABS_X, 6}, {EV_ABS, ABS_PRESSURE, 12}, kSyn});
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(frames[0].in_range);
  EXPECT_TRUE(frames[1].in_range);
  EXPECT_EQ(frames[1].x, 6);
  EXPECT_EQ(frames[1].pressure, 12);
}

// The NuVision Solo 10 Draw (libwacom issue 70): BTN_TOOL_RUBBER while BTN_TOOL_PEN is still down.
TEST(EvdevPenState, AToolTakingOverMakesTheOldOneLeaveFirst) {
  EvdevPenState s(pen_with_tools());
  const auto frames = feed(s, {{EV_KEY, BTN_TOOL_PEN, 1},
                               {EV_ABS, ABS_X, 70},
                               kSyn,
                               {EV_KEY, BTN_TOOL_RUBBER, 1},
                               {EV_KEY, BTN_TOUCH, 1},
                               {EV_ABS, ABS_X, 71},
                               kSyn,
                               {EV_KEY, BTN_TOOL_PEN, 0},
                               kSyn,  // late release of the pen: the rubber stays
                               {EV_KEY, BTN_TOUCH, 0},
                               {EV_KEY, BTN_TOOL_RUBBER, 0},
                               kSyn});
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_TRUE(frames[0].in_range);
  EXPECT_FALSE(frames[0].rubber);
  // The pen leaves, with nothing pressed, then the rubber arrives touching.
  EXPECT_FALSE(frames[1].in_range);
  EXPECT_FALSE(frames[1].rubber);
  EXPECT_FALSE(frames[1].touch);
  EXPECT_TRUE(frames[2].in_range);
  EXPECT_TRUE(frames[2].rubber);
  EXPECT_TRUE(frames[2].touch);
  EXPECT_EQ(frames[2].x, 71);
  EXPECT_TRUE(frames[3].rubber);
  EXPECT_TRUE(frames[3].in_range);
  EXPECT_FALSE(frames[4].in_range);
  EXPECT_TRUE(frames[4].rubber);
}

TEST(EvdevPenState, SynDroppedDiscardsUpToTheNextReport) {
  EvdevPenState s(pen_with_tools());
  const auto frames = feed(s, {{EV_KEY, BTN_TOOL_PEN, 1},
                               {EV_ABS, ABS_X, 1},
                               kSyn,
                               {EV_SYN, SYN_DROPPED, 0},
                               {EV_ABS, ABS_X, 999},
                               kSyn,  // discarded, frame too
                               {EV_ABS, ABS_Y, 2},
                               kSyn});
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].x, 1);
  EXPECT_EQ(frames[1].y, 2);
}

TEST(EvdevPenState, ButtonsAndTiltAreCarried) {
  EvdevDevice d = pen_with_tools();
  d.tilt_x = EvdevAxis{-64, 63, 57, 0};
  d.tilt_y = EvdevAxis{-64, 63, 57, 0};
  EvdevPenState s(d);
  const auto frames = feed(s, {{EV_KEY, BTN_TOOL_PEN, 1},
                               {EV_KEY, BTN_STYLUS, 1},
                               {EV_ABS, ABS_TILT_X, -20},
                               {EV_ABS, ABS_TILT_Y, 30},
                               kSyn,
                               {EV_KEY, BTN_STYLUS, 0},
                               {EV_KEY, BTN_STYLUS2, 1},
                               kSyn,
                               {EV_KEY, BTN_TOOL_MOUSE, 1},
                               kSyn});  // a puck is not a pen: ignored
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_TRUE(frames[0].barrel);
  EXPECT_EQ(frames[0].tilt_x, -20);
  EXPECT_EQ(frames[0].tilt_y, 30);
  EXPECT_FALSE(frames[1].barrel);
  EXPECT_TRUE(frames[1].secondary_barrel);
  EXPECT_TRUE(frames[2].in_range);
}

TEST(EvdevPenState, TheAxesStartAtTheNodesValues) {
  EvdevDevice d = pen_with_tools();
  d.x->value = 444;
  d.y->value = 333;
  EvdevPenState s(d);
  const auto frames = feed(s, {{EV_KEY, BTN_TOOL_PEN, 1}, kSyn});
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].x, 444);
  EXPECT_EQ(frames[0].y, 333);
}

}  // namespace
}  // namespace inkshape::host
