#include "inkshape/host/evdev/evdev_device.h"

#include <linux/input-event-codes.h>

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

TEST(EvdevDevice, APenTabletHasAbsolutePositionAndAPenToolOrStylusButton) {
  EvdevDevice d;
  d.keys = {BTN_TOOL_PEN};
  EXPECT_FALSE(d.is_pen_tablet());  // no axes yet
  d.x = EvdevAxis{0, 100, 0, 0};
  d.y = EvdevAxis{0, 100, 0, 0};
  EXPECT_TRUE(d.is_pen_tablet());
  d.keys = {BTN_STYLUS};
  EXPECT_TRUE(d.is_pen_tablet());
  d.keys = {BTN_LEFT, BTN_TOUCH};  // a touch screen or a mouse
  EXPECT_FALSE(d.is_pen_tablet());
}

TEST(EvdevDevice, ToolKeysAreThePenLikeTools) {
  EvdevDevice d;
  EXPECT_FALSE(d.has_tool_keys());
  d.keys = {BTN_TOOL_MOUSE, BTN_TOOL_FINGER};
  EXPECT_FALSE(d.has_tool_keys());
  d.keys = {BTN_TOOL_RUBBER};
  EXPECT_TRUE(d.has_tool_keys());
  d.keys = {BTN_TOOL_PENCIL};
  EXPECT_TRUE(d.has_tool_keys());
}

TEST(EvdevDevice, EachPenAxisHasItsSlotAndOtherAxesNone) {
  EvdevDevice d;
  EXPECT_EQ(d.pen_axis(ABS_X), &d.x);
  EXPECT_EQ(d.pen_axis(ABS_Y), &d.y);
  EXPECT_EQ(d.pen_axis(ABS_PRESSURE), &d.pressure);
  EXPECT_EQ(d.pen_axis(ABS_TILT_X), &d.tilt_x);
  EXPECT_EQ(d.pen_axis(ABS_TILT_Y), &d.tilt_y);
  EXPECT_EQ(d.pen_axis(ABS_DISTANCE), nullptr);
  EXPECT_EQ(d.pen_axis(ABS_WHEEL), nullptr);
}

}  // namespace
}  // namespace inkshape::host
