#include "inkshape/host/evdev/evdev_reports.h"

#include <linux/input-event-codes.h>

#include <gtest/gtest.h>

#include "inkshape/host/hid/pen_layout.h"
#include "inkshape/host/hid/report_decoder.h"
#include "inkshape/host/hid/report_descriptor.h"

namespace inkshape::host {
namespace {

/// The Cintiq 24HD pen's node (linuxwacom wiki): X 200..104280 and Y 200..65400 at 200 units/mm,
/// 2048 pressure levels, tilt -64..63 at 57 units/radian.
EvdevDevice cintiq() {
  EvdevDevice d;
  d.name = "Wacom Cintiq 24HD touch Pen";
  d.vendor_id = 0x056a;
  d.product_id = 0x00f8;
  d.x = EvdevAxis{200, 104280, 200, 0};
  d.y = EvdevAxis{200, 65400, 200, 0};
  d.pressure = EvdevAxis{0, 2047, 0, 0};
  d.tilt_x = EvdevAxis{-64, 63, 57, 0};
  d.tilt_y = EvdevAxis{-64, 63, 57, 0};
  d.keys = {BTN_TOOL_PEN, BTN_TOOL_RUBBER, BTN_TOUCH, BTN_STYLUS, BTN_STYLUS2};
  return d;
}

/// The layout inkshape's own HID parser finds in the synthesized descriptor: the independent
/// check that the descriptor says what the node does.
PenReportLayout layout_of(const EvdevDevice& d) {
  auto desc = parse_report_descriptor(evdev_report_descriptor(d));
  EXPECT_TRUE(desc) << desc.error().message;
  auto pen = discover_pen(*desc);
  EXPECT_TRUE(pen) << pen.error().message;
  EXPECT_EQ(pen->reports.size(), 1u);
  return pen->reports.front();
}

TEST(EvdevReports, TheDescriptorDeclaresTheNodesRangesAndPhysicalSize) {
  const PenReportLayout l = layout_of(cintiq());
  ASSERT_TRUE(l.x && l.y && l.pressure && l.tilt_x && l.tilt_y);
  EXPECT_EQ(l.x->logical_min, 200);
  EXPECT_EQ(l.x->logical_max, 104280);
  EXPECT_NEAR(*l.x->physical_max - *l.x->physical_min, (104280 - 200) / 200.0, 0.01);  // mm
  EXPECT_NEAR(*l.y->physical_max - *l.y->physical_min, (65400 - 200) / 200.0, 0.01);
  EXPECT_EQ(l.pressure->logical_max, 2047);
  // 63 units at 57 units/radian is 63.3 degrees.
  EXPECT_NEAR(*l.tilt_x->physical_max, 63.0 / 57.0 * 180.0 / 3.14159265358979, 0.01);
  EXPECT_NEAR(*l.tilt_y->physical_min, -64.0 / 57.0 * 180.0 / 3.14159265358979, 0.01);
  EXPECT_FALSE(l.uses_report_id);
  // With pressure, contact is the pressure thresholds' (libinput ignores BTN_TOUCH then).
  EXPECT_FALSE(l.tip);
  EXPECT_FALSE(l.eraser);
  EXPECT_TRUE(l.in_range && l.invert && l.barrel && l.secondary_barrel);
}

TEST(EvdevReports, ANodeWithoutPressureTouchesByItsSwitchAndOneWithoutToolsHasNoInRange) {
  EvdevDevice d = cintiq();
  d.pressure.reset();
  d.tilt_x.reset();
  d.tilt_y.reset();
  d.keys = {BTN_TOUCH};
  const PenReportLayout l = layout_of(d);
  EXPECT_TRUE(l.tip);
  EXPECT_TRUE(l.eraser);
  EXPECT_FALSE(l.in_range);
  EXPECT_FALSE(l.invert);
  EXPECT_FALSE(l.pressure);
  EXPECT_FALSE(l.tilt_x);
}

TEST(EvdevReports, TiltWithoutAResolutionIsLibinputsSixtyFourDegrees) {
  EvdevDevice d = cintiq();
  d.tilt_x = EvdevAxis{0, 127, 0, 0};  // older Wacom kernels: 0..127, no resolution
  const PenReportLayout l = layout_of(d);
  EXPECT_NEAR(*l.tilt_x->physical_min, -64.0, 1e-9);
  EXPECT_NEAR(*l.tilt_x->physical_max, 64.0, 1e-9);
}

TEST(EvdevReports, AReportDecodesToTheFramesValues) {
  const EvdevDevice d = cintiq();
  ReportDecoder decoder(PenLayout{{layout_of(d)}, ""});
  EvdevPenFrame f;
  f.in_range = true;
  f.rubber = true;
  f.touch = true;
  f.barrel = true;
  f.x = 85450;
  f.y = 38661;
  f.pressure = 1500;
  f.tilt_x = -40;
  f.tilt_y = 59;
  const auto bytes = evdev_report(d, f);
  auto r = decoder.decode(bytes);
  ASSERT_TRUE(r && *r);
  const DecodedPenReport& p = **r;
  EXPECT_TRUE(p.in_range);
  EXPECT_TRUE(p.invert);
  EXPECT_TRUE(p.barrel);
  EXPECT_FALSE(p.secondary_barrel);
  EXPECT_EQ(p.x, 85450);
  EXPECT_EQ(p.y, 38661);
  EXPECT_EQ(p.pressure, 1500);
  EXPECT_EQ(p.tilt_x, -40);
  EXPECT_EQ(p.tilt_y, 59);
  f.in_range = false;
  auto out = decoder.decode(evdev_report(d, f));
  ASSERT_TRUE(out && *out);
  EXPECT_FALSE((*out)->in_range);
  EXPECT_FALSE((*out)->invert);
  EXPECT_FALSE((*out)->barrel);
}

TEST(EvdevReports, TheSwitchOfANodeWithoutPressureIsTipOrEraser) {
  EvdevDevice d = cintiq();
  d.pressure.reset();
  ReportDecoder decoder(PenLayout{{layout_of(d)}, ""});
  EvdevPenFrame f;
  f.in_range = f.touch = true;
  auto pen = decoder.decode(evdev_report(d, f));
  ASSERT_TRUE(pen && *pen);
  EXPECT_TRUE((*pen)->tip);
  EXPECT_FALSE((*pen)->eraser);
  f.rubber = true;
  auto rubber = decoder.decode(evdev_report(d, f));
  ASSERT_TRUE(rubber && *rubber);
  EXPECT_FALSE((*rubber)->tip);
  EXPECT_TRUE((*rubber)->eraser);
}

TEST(EvdevReports, DeviceInfoCarriesTheIdentityAndDescriptor) {
  const EvdevDevice d = cintiq();
  const DeviceInfo info = evdev_device_info(d);
  EXPECT_EQ(info.name, d.name);
  EXPECT_EQ(info.vendor_id, 0x056a);
  EXPECT_EQ(info.product_id, 0x00f8);
  EXPECT_EQ(info.report_descriptor, evdev_report_descriptor(d));
}

}  // namespace
}  // namespace inkshape::host
