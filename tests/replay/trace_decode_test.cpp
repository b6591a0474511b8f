#include "inkshape/replay/trace_decode.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "test_data.h"

namespace inkshape::replay {
namespace {

struct Case {
  std::string file;
  std::string descriptor;  // for usbhid-dump captures: the interface's descriptor
  std::uint16_t vid, pid;
  std::size_t strokes;  // MANIFEST.md
};

// Stroke counts from MANIFEST.md. One disagreement, on purpose: the Huion H610 capture starts
// with a 7-report touch of at most 12/2047 (0.6 %) pressure that never moves; MANIFEST counts
// tip-switch edges (2), but a resting nib below the contact threshold must not draw (libinput
// rule, the "a resting pen does not draw"), so one stroke is right.
const std::vector<Case> kCases = {
    {"digimend_huion_hs610_vendor_pen_pressure.usbhid-dump.txt", "digimend_huion_hs610_if0_vendor.hex", 0x256c, 0x006d,
     1},
    {"digimend_huion_hs610_vendor_pen_tilt.usbhid-dump.txt", "digimend_huion_hs610_if0_vendor.hex", 0x256c, 0x006d, 5},
    {"digimend_huion_hs610_firmware_pen_pressure.usbhid-dump.txt", "digimend_huion_hs610_if1_pen.hex", 0x256c, 0x006d,
     1},
    {"digimend_xppen_deco01v2revb_pen_pressure.usbhid-dump.txt", "digimend_xppen_deco01v2revb_if2_pen.hex", 0x28bd,
     0x0905, 1},
    {"digimend_ugee_m708v2_pen_pressure.usbhid-dump.txt", "digimend_ugee_m708v2_if1_pen.hex", 0x28bd, 0x0907, 2},
    {"digimend_10moons_10x6_pen_pressure.usbhid-dump.txt", "digimend_10moons_10x6_if2.hex", 0x08f2, 0x6811, 1},
    {"digimend_kye_easypen_m406_pen_pressure.usbhid-dump.txt", "digimend_kye_easypen_m406.hex", 0x0458, 0x5005, 1},
    {"digimend_huion_h610_pen_pressure.usbhid-dump.txt", "digimend_huion_h610_if0.hex", 0x256c, 0x006e, 1},
    {"digimend_waltop_media_14_1_tip.usbhid-dump.txt", "digimend_waltop_media_14_1.hex", 0x172f, 0x0500, 4},
    {"digimend_kye_gpen_560_hid_hover.usbhid-dump.txt", "digimend_kye_gpen_560.hex", 0x0458, 0x5003, 0},
    {"digimend_kye_gpen_560_hid_tip.usbhid-dump.txt", "digimend_kye_gpen_560.hex", 0x0458, 0x5003, 4},
    // In Range inverted (set only as the pen leaves): found from the reports, no quirk names them.
    {"digimend_huion_h58l_pen_coords.usbhid-dump.txt", "digimend_huion_h58l_if0.hex", 0x256c, 0x006e, 4},
    {"digimend_yiynova_mvp20u_rh_pen_tilt.usbhid-dump.txt", "digimend_yiynova_mvp20u_rh_if0.hex", 0x5543, 0x004d, 4},
    {"whd_wacom_penpartner.hid.txt", "", 0, 0, 3},
    {"kernel_huion_kamvas13gen3_firmware_examples.hid.txt", "", 0, 0, 1},
};

TraceDecode decode(const Case& c, DecodeOptions& o) {
  auto rec = host::parse_trace(test::read_file("hid/recordings/" + c.file));
  EXPECT_TRUE(rec) << c.file << ": " << rec.error().message;
  auto quirks = host::load_quirks_dir(INKSHAPE_QUIRKS_DIR);
  EXPECT_TRUE(quirks);
  o.quirks = *quirks;
  if (!c.descriptor.empty()) o.overrides.descriptor = test::descriptor(c.descriptor);
  if (c.vid) {
    o.overrides.vendor_id = c.vid;
    o.overrides.product_id = c.pid;
  }
  return decode_trace(*rec, o);
}

TEST(TraceDecode, EveryRealRecordingGivesTheStrokesItHolds) {
  for (const Case& c : kCases) {
    DecodeOptions o;
    const TraceDecode td = decode(c, o);
    ASSERT_GE(td.pen_devices(), 1u) << c.file;
    EXPECT_EQ(td.sketch.strokes.size(), c.strokes) << c.file;
    for (const core::Stroke& s : td.sketch.strokes) {
      EXPECT_GE(s.points.size(), 1u);
      for (const core::StrokePoint& p : s.points) {
        EXPECT_GE(p.pressure, 0.0) << c.file;
        EXPECT_LE(p.pressure, 1.0) << c.file;
        EXPECT_GE(p.x, 0.0) << c.file;
        EXPECT_LE(p.x, 1024.0) << c.file;
        EXPECT_GE(p.y, 0.0) << c.file;
        EXPECT_LE(p.y, 768.0) << c.file;
      }
    }
    for (const DeviceDecode& d : td.devices) EXPECT_EQ(d.stats.bad_reports, 0u) << c.file;
  }
}

// The two UC-Logic captures whose In Range bit is set only as the pen leaves draw their four
// strokes with the quirks (InRangeInverted) and without them (detected from the reports), and
// the pipeline says which mode it read.
TEST(TraceDecode, InvertedInRangeIsFoundWithoutAQuirk) {
  for (const char* file :
       {"digimend_huion_h58l_pen_coords.usbhid-dump.txt", "digimend_yiynova_mvp20u_rh_pen_tilt.usbhid-dump.txt"}) {
    const auto it = std::find_if(kCases.begin(), kCases.end(), [&](const Case& c) { return c.file == file; });
    ASSERT_NE(it, kCases.end());
    auto rec = host::parse_trace(test::read_file(std::string("hid/recordings/") + file));
    ASSERT_TRUE(rec);
    DecodeOptions bare;  // no quirks at all
    bare.overrides.descriptor = test::descriptor(it->descriptor);
    const TraceDecode td = decode_trace(*rec, bare);
    EXPECT_EQ(td.sketch.strokes.size(), 4u) << file;
    ASSERT_EQ(td.devices.size(), 1u);
    EXPECT_EQ(td.devices[0].in_range_mode, "inverted (detected)") << file;
    DecodeOptions quirked;
    const TraceDecode tq = decode(*it, quirked);
    EXPECT_EQ(tq.devices[0].in_range_mode, "inverted (quirk)") << file;
    EXPECT_EQ(tq.sketch.strokes.size(), 4u) << file;
  }
}

// Huion native mode after the 0xC8 switch: pressure reaches full scale (8191 / 8191).
TEST(TraceDecode, HuionNativePressureReachesFullScale) {
  DecodeOptions o;
  const TraceDecode td = decode(kCases[0], o);
  double maxp = 0;
  for (const auto& s : td.sketch.strokes)
    for (const auto& p : s.points) maxp = std::max(maxp, p.pressure);
  EXPECT_DOUBLE_EQ(maxp, 1.0);
}

TEST(TraceDecode, WithoutQuirksAnOpaqueVendorInterfaceHasNoPen) {
  DecodeOptions o;
  auto rec = host::parse_trace(test::read_file("hid/recordings/" + kCases[0].file));
  ASSERT_TRUE(rec);
  o.overrides.descriptor = test::descriptor(kCases[0].descriptor);
  const TraceDecode td = decode_trace(*rec, o);
  EXPECT_EQ(td.pen_devices(), 0u);
  EXPECT_NE(td.devices[0].error.find("no pen collection"), std::string::npos);
}

TEST(TraceDecode, RecordingWithoutDescriptorSaysSo) {
  auto rec = host::parse_trace(test::read_file("hid/recordings/lkml_wacom_aes_eraser_prox_fragment.hid.txt"));
  ASSERT_TRUE(rec);
  const TraceDecode td = decode_trace(*rec, {});
  ASSERT_EQ(td.pen_devices(), 0u);
  EXPECT_NE(td.devices[0].error.find("--descriptor"), std::string::npos);
}

// Reports shorter than the layout are counted and named with their line; the rest decodes.
TEST(TraceDecode, MalformedReportsAreCountedNotFatal) {
  auto rec =
      host::parse_trace(test::read_file("hid/recordings/digimend_huion_hs610_firmware_pen_pressure.usbhid-dump.txt"));
  ASSERT_TRUE(rec);
  rec->events[100].bytes.resize(4);
  rec->events[200].bytes[0] = 0x42;  // unknown report ID
  DecodeOptions o;
  o.overrides.descriptor = test::descriptor("digimend_huion_hs610_if1_pen.hex");
  const TraceDecode td = decode_trace(*rec, o);
  EXPECT_EQ(td.devices[0].stats.bad_reports, 1u);
  EXPECT_EQ(td.devices[0].stats.other_reports, 1u);
  ASSERT_EQ(td.devices[0].report_errors.size(), 1u);
  EXPECT_NE(td.devices[0].report_errors[0].find("line"), std::string::npos);
  EXPECT_EQ(td.sketch.strokes.size(), 1u);
}

// The trace ends while the pen is down (device gone): the stroke is cancelled, earlier ones stay.
TEST(TraceDecode, DeviceLostMidStrokeCancelsOnlyThatStroke) {
  auto rec = host::parse_trace(test::read_file("hid/recordings/digimend_ugee_m708v2_pen_pressure.usbhid-dump.txt"));
  ASSERT_TRUE(rec);
  DecodeOptions o;
  o.overrides.descriptor = test::descriptor("digimend_ugee_m708v2_if1_pen.hex");
  const TraceDecode full = decode_trace(*rec, o);
  ASSERT_EQ(full.sketch.strokes.size(), 2u);
  // cut the recording in the middle of the second stroke
  const double t_mid = full.sketch.strokes[1].points[full.sketch.strokes[1].points.size() / 2].t;
  while (!rec->events.empty() && static_cast<double>(rec->events.back().time_us) / 1e6 > t_mid) rec->events.pop_back();
  const TraceDecode cut = decode_trace(*rec, o);
  EXPECT_EQ(cut.sketch.strokes.size(), 1u);
  EXPECT_EQ(cut.devices[0].cancelled, 1u);
  EXPECT_EQ(cut.sketch.strokes[0], full.sketch.strokes[0]);
}

}  // namespace
}  // namespace inkshape::replay
