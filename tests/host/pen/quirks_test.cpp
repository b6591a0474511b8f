#include "inkshape/host/pen/quirks.h"

#include <gtest/gtest.h>

#include "inkshape/host/pen/pen_pipeline.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

TEST(Quirks, BundledFilesParse) {
  auto q = load_quirks_dir(INKSHAPE_QUIRKS_DIR);
  ASSERT_TRUE(q) << q.error().message;
  EXPECT_GE(q->size(), 5u);
}

TEST(Quirks, ParsesEveryKind) {
  auto q = parse_quirks(R"(
# comment
[Example]
MatchVidPid=256c:006d
MatchUsagePage=0xff00
MatchName=Tablet
ReportLayout=id=8 bytes=12 skip_if=1:0xe0:0xe0 in_range=1.7 tip=1.0 x=2:16:0:50800 y=4:16:0:31750 pressure=6:16:0:8191 tilt_x=10:8s:-60:60
PhysicalSize=254x158.75
PressureOffset=12
PressureThresholds=0.1:0.02
TiltRange=-60:60
SwapAxes=1
InvertY=1
UclogicInit=v2
InRangeInverted=1
[Replacement]
MatchVidPid=1234:5678
ReplaceDescriptor=05 0d 09 02 a1 01 c0
InRangeNone=1
)",
                        "test.quirks");
  ASSERT_TRUE(q) << q.error().message;
  ASSERT_EQ(q->size(), 2u);
  const Quirk& a = (*q)[0];
  EXPECT_EQ(*a.vendor_id, 0x256c);
  EXPECT_EQ(*a.usage_page, 0xff00);
  ASSERT_TRUE(a.layout);
  EXPECT_EQ(a.layout->report_id, 8);
  EXPECT_EQ(a.layout->in_range->bit_offset, 15u);
  EXPECT_EQ(a.layout->x->bit_offset, 16u);
  EXPECT_EQ(a.layout->x->logical_max, 50800);
  EXPECT_TRUE(a.layout->tilt_x->is_signed);
  EXPECT_EQ(a.layout->skip_if.size(), 1u);
  EXPECT_EQ(*a.pressure_offset, 12);
  EXPECT_TRUE(a.swap_axes);
  EXPECT_TRUE(a.invert_y);
  EXPECT_EQ(a.uclogic, UclogicInit::v2);
  EXPECT_EQ(a.in_range_mode, InRangeMode::inverted);
  EXPECT_EQ((*q)[1].descriptor->size(), 7u);
  EXPECT_EQ((*q)[1].in_range_mode, InRangeMode::none);
}

TEST(Quirks, ErrorsNameFileAndLine) {
  const std::pair<const char*, const char*> bad[] = {
      {"[A]\nMatchVidPid=zz:01\n", "x.quirks:2"},
      {"MatchVidPid=256c:006d\n", "outside a [section]"},
      {"[A]\nMatchVidPid=256c:006d\nFrobnicate=1\n", "unknown key"},
      {"[A]\nMatchVidPid=256c:006d\nReportLayout=id=8 x=2:16\n", "needs x and y"},
      {"[A]\nMatchVidPid=256c:006d\nReportLayout=id=8 x=2:40 y=4:16\n", "bit size"},
      {"[A]\nPhysicalSize=10x10\n", "no Match key"},
      {"[A]\nMatchVidPid=256c:006d\nInRangeNone=yes\n", "InRangeNone needs 0 or 1"},
  };
  for (const auto& [text, msg] : bad) {
    auto q = parse_quirks(text, "x.quirks");
    ASSERT_FALSE(q) << text;
    EXPECT_NE(q.error().message.find(msg), std::string::npos) << q.error().message;
  }
}

// Huion native mode: the interface's descriptor is one opaque vendor field, so the pen exists
// only through the quirk's report layout.
TEST(Quirks, ReplacementLayoutMakesAnOpaqueInterfaceAPen) {
  auto quirks = load_quirks_dir(INKSHAPE_QUIRKS_DIR);
  ASSERT_TRUE(quirks);
  DeviceInfo d;
  d.vendor_id = 0x256c;
  d.product_id = 0x006d;
  d.report_descriptor = test::descriptor("digimend_huion_hs610_if0_vendor.hex");
  auto none = resolve_device(d, {}, {});
  EXPECT_FALSE(none);
  auto r = resolve_device(d, *quirks, {});
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->layout.reports.size(), 1u);
  EXPECT_EQ(r->layout.reports[0].x->logical_max, 50800);
  EXPECT_EQ(r->uclogic, UclogicInit::v2);
  bool in_mm = false;
  const TabletArea a = tablet_extent(r->layout, &in_mm);
  EXPECT_TRUE(in_mm);
  EXPECT_NEAR(a.width, 254.0, 1e-9);
  // Another product with the same descriptor gets nothing.
  d.product_id = 0x1234;
  EXPECT_FALSE(resolve_device(d, *quirks, {}));
}

TEST(Quirks, ReplacementDescriptorIsParsedInstead) {
  auto q = parse_quirks(
      "[R]\nMatchVidPid=1234:5678\nReplaceDescriptor=05 0d 09 02 a1 01 09 42 09 32 15 00 25 01 75 01 95 02 81 02 95 06 "
      "81 03 05 01 09 30 09 31 26 ff 00 75 08 95 02 81 02 c0\n",
      "r.quirks");
  ASSERT_TRUE(q) << q.error().message;
  DeviceInfo d;
  d.vendor_id = 0x1234;
  d.product_id = 0x5678;
  d.report_descriptor = {0x06, 0x00, 0xff, 0x09, 0x01, 0xa1, 0x01, 0x75, 0x08, 0x95, 0x03, 0x81, 0x02, 0xc0};
  auto r = resolve_device(d, *q, {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->layout.reports[0].x->logical_max, 255);
}

TEST(Quirks, TiltRangeFixAndAxes) {
  auto q = parse_quirks("[T]\nMatchVidPid=28bd:0905\nTiltRange=-60:60\nSwapAxes=1\nPressureOffset=9\n", "t.quirks");
  ASSERT_TRUE(q);
  PenLayout l;
  PenReportLayout r;
  r.tilt_x = FieldLocation{0, 8, true, -127, 127, -127.0, 127.0};
  l.reports = {r};
  apply_layout_quirk((*q)[0], l);
  EXPECT_EQ(l.reports[0].tilt_x->logical_min, -60);
  EXPECT_EQ(*l.reports[0].tilt_x->physical_max, 60.0);
  NormalizerConfig c;
  apply_normalizer_quirk((*q)[0], c);
  EXPECT_TRUE(c.swap_axes);
  EXPECT_EQ(*c.pressure_offset, 9);
}

// Found by fuzzing: a tilt range past what an int64 holds was undefined behaviour when cast, as
// was a 16-digit hex integer, and "nan" or "inf" read as numbers that every range check lets
// through.
TEST(Quirks, ValuesOutsideWhatATabletCanHaveAreErrors) {
  for (const char* bad : {"TiltRange=-2e59:60", "TiltRange=-60:181", "TiltRange=nan:60", "PhysicalSize=infx100",
                          "PhysicalSize=200x1e6", "PressureThresholds=nan:0.1",
                          "PressureMax=0xffffffffffffffff", "PressureMax=99999999999999999999"}) {
    auto q = parse_quirks(std::string("[T]\nMatchVidPid=28bd:0905\n") + bad + "\n", "t.quirks");
    ASSERT_FALSE(q) << bad;
    EXPECT_NE(q.error().message.find("t.quirks:3"), std::string::npos) << q.error().message;
  }
  EXPECT_TRUE(parse_quirks("[T]\nMatchVidPid=28bd:0905\nTiltRange=-90:90\nPhysicalSize=254x158.75\n", "t.quirks"));
}

}  // namespace
}  // namespace inkshape::host
