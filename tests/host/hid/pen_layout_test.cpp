#include "inkshape/host/hid/pen_layout.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "test_data.h"

namespace inkshape::host {
namespace {

struct Expect {
  int report_id;
  std::int64_t x_max, y_max, pressure_max;  // -1: no pressure field
  double width_mm;                          // 0: units give no millimetres
};

// What each descriptor's bytes declare for its best pen report. Checked by hand against HID 1.11:
// - HS610 if1: see report_descriptor_test; unit 0x33 (inch^3) is not a length, so no mm.
// - Wacom Intuos S (CTL-4100): pen only on vendor page 0xFF0D, whose 0x0130 is Generic Desktop X;
//   152 mm wide, as Wacom's specification gives (152 x 95 mm).
// - Huion Kamvas 13 as rewritten by hid-uclogic: 293.75 mm, the GS1331's 11.57-inch active width.
const std::map<std::string, Expect> kExpect = {
    {"digimend_10moons_10x6_if2.hex", {5, 0, 0, 0, 203.2}},
    {"digimend_huion_h610_if0.hex", {7, 0, 0, 0, 254.0}},
    // X: Physical Maximum 8000 at exponent -3 in inches (0x13) = 203.2 mm; logical 32000, 20000.
    {"digimend_huion_h58l_if0.hex", {7, 32000, 20000, 2047, 203.2}},
    // X: 17121 x 10^-3 inch = 434.87 mm (a 20-inch display); logical 34242 by 18794.
    {"digimend_yiynova_mvp20u_rh_if0.hex", {7, 34242, 18794, 2047, 434.87}},
    {"digimend_huion_hs610_if1_pen.hex", {10, 32767, 32767, 8191, 0}},
    {"digimend_kye_easypen_m406.hex", {16, 15360, 10240, 1023, 0}},
    {"digimend_kye_gpen_560.hex", {2, 12000, 9000, 0, 0}},
    {"digimend_ugee_m708v2_if1_pen.hex", {7, 0, 0, 8191, 253.97}},
    {"digimend_waltop_media_14_1.hex", {16, 16383, 16383, 0, 0}},
    {"digimend_xppen_deco01v2revb_if2_pen.hex", {7, 0, 0, 2047, 230.1}},
    {"kernel_huion_kamvas13gen3_hidraw1_pen_touch.hex", {10, 32767, 32767, 0, 0}},
    {"whd_elan_touch_pen_04f3_2fc2.hex", {7, 0, 0, 0, 345.0}},
    {"whd_gaomon_m10k2018_256c_006e.hex", {10, 32767, 32767, 4095, 0}},
    {"whd_goodix_touch_pen_27c6_0111.hex", {8, 0, 0, 0, 294.0}},
    {"whd_huion_hs610_if1_pen_256c_006d.hex", {10, 32767, 32767, 8191, 0}},
    {"whd_huion_inspiroy2s_pen_256c_0066.hex", {10, 32767, 32767, 0, 0}},
    {"whd_huion_kamvas13_if1_pen_touch_256c_006d.hex", {10, 32767, 32767, 0, 0}},
    {"whd_huion_kamvas13_uclogic_generated_256c_006d.hex", {8, 0, 0, 0, 293.75}},
    {"whd_huion_kamvas_pro19_256c_006b.hex", {10, 32767, 32767, 0, 0}},
    {"whd_surface_book2_ipts_045e_0021.hex", {1, 0, 0, 0, 285.3}},
    {"whd_surface_go2_elan_04f3_2a1c.hex", {7, 0, 0, 0, 222.0}},
    {"whd_surface_pro2_pen_045e_07a9.hex", {2, 0, 0, 0, 234.72}},
    {"whd_veikk_s640_2feb_0001.hex", {2, 0, 0, 0, 20.83}},
    {"whd_wacom_aes_i2c_2d1f_0066.hex", {2, 0, 0, 0, 285.27}},
    {"whd_wacom_intuos_pro_m_gen3_056a_03f7.hex", {6, 0, 0, 0, 263.0}},
    {"whd_wacom_intuos_s_gen3_056a_0374.hex", {16, 0, 0, 0, 152.0}},
    {"whd_wacom_one_pen_display_056a_03a6.hex", {6, 0, 0, 0, 294.34}},
    {"whd_xppen_artist10s_5543_004a.hex", {7, 0, 0, 0, 216.94}},
    {"whd_xppen_artist24pro_28bd_092d.hex", {7, 0, 0, 0, 526.29}},
    {"whd_xppen_deco01v2_28bd_0905.hex", {2, 0, 0, 0, 254.0}},
    {"whd_xppen_decomini4_28bd_0929.hex", {7, 0, 0, 0, 101.6}},
};

// Vendor-only interfaces, a dial, and legacy Wacom protocols whose pen hides in vendor usages.
const std::vector<std::string> kNoPen = {"digimend_huion_hs610_if0_vendor.hex",
                                         "digimend_xppen_deco01v2revb_if3_vendor.hex",
                                         "kernel_huion_kamvas13gen3_hidraw0_vendor.hex",
                                         "kernel_huion_kamvas13gen3_hidraw2_dial.hex",
                                         "whd_wacom_graphire4_056a_0015.hex",
                                         "whd_wacom_penpartner_056a_0061.hex"};

TEST(PenLayout, FoundInEveryPenDescriptorWithDeclaredRanges) {
  for (const auto& [file, e] : kExpect) {
    auto d = parse_report_descriptor(test::descriptor(file));
    ASSERT_TRUE(d) << file;
    auto pen = discover_pen(*d);
    ASSERT_TRUE(pen) << file << ": " << pen.error().message;
    const PenReportLayout& r = pen->reports.front();
    EXPECT_EQ(r.report_id, e.report_id) << file;
    ASSERT_TRUE(r.x && r.y) << file;
    EXPECT_TRUE(r.tip || r.in_range || r.pressure) << file;
    if (e.x_max) {
      EXPECT_EQ(r.x->logical_max, e.x_max) << file;
    }
    if (e.y_max) {
      EXPECT_EQ(r.y->logical_max, e.y_max) << file;
    }
    if (e.pressure_max > 0) {
      ASSERT_TRUE(r.pressure) << file;
      EXPECT_EQ(r.pressure->logical_max, e.pressure_max) << file;
    }
    if (e.width_mm > 0) {
      ASSERT_TRUE(r.x->physical_max) << file;
      EXPECT_NEAR(*r.x->physical_max - *r.x->physical_min, e.width_mm, 0.01) << file;
    } else {
      EXPECT_FALSE(r.x->physical_max) << file;
    }
    EXPECT_LE(r.x->bit_offset + r.x->bit_size, r.report_bytes * 8) << file;
  }
}

TEST(PenLayout, NoPenIsAClearError) {
  for (const std::string& file : kNoPen) {
    auto d = parse_report_descriptor(test::descriptor(file));
    ASSERT_TRUE(d) << file;
    auto pen = discover_pen(*d);
    ASSERT_FALSE(pen) << file;
    EXPECT_NE(pen.error().message.find("no pen collection"), std::string::npos);
  }
}

TEST(PenLayout, EveryDescriptorIsClassified) {
  EXPECT_EQ(kExpect.size() + kNoPen.size(), test::files_in("hid/rdesc", ".hex").size());
}

// XP-Pen/Huion: Push, Usage Page (GD), X, Y, Pop, then Usage 0x30/0x3D/0x3E are Tip Pressure and
// tilt on the Digitizers page restored by Pop.
TEST(PenLayout, PressureAndTiltAfterPop) {
  auto d = parse_report_descriptor(test::descriptor("digimend_xppen_deco01v2revb_if2_pen.hex"));
  ASSERT_TRUE(d);
  auto pen = discover_pen(*d);
  ASSERT_TRUE(pen);
  const PenReportLayout& r = pen->reports.front();
  ASSERT_TRUE(r.pressure);
  ASSERT_TRUE(r.tilt_x);
  ASSERT_TRUE(r.tilt_y);
  EXPECT_TRUE(r.tilt_x->is_signed);
}

// The H610 declares a Pen (report 7) but sends its pen as a pointer with Tip Pressure (report 9):
// both are candidates, the Pen ranked first.
TEST(PenLayout, PointerWithPressureIsALowerRankedCandidate) {
  auto d = parse_report_descriptor(test::descriptor("digimend_huion_h610_if0.hex"));
  ASSERT_TRUE(d);
  auto pen = discover_pen(*d);
  ASSERT_TRUE(pen);
  ASSERT_EQ(pen->reports.size(), 2u);
  EXPECT_EQ(pen->reports[0].report_id, 7);
  EXPECT_EQ(pen->reports[1].report_id, 9);
  EXPECT_GT(pen->reports[0].rank, pen->reports[1].rank);
  ASSERT_TRUE(pen->reports[1].tip);  // Button 1
  ASSERT_TRUE(pen->reports[1].pressure);
}

TEST(PenLayout, LengthUnits) {
  ReportField f;
  f.unit = 0x11;  // SI linear: cm
  f.unit_exponent = -2;
  EXPECT_NEAR(*field_length_mm(f, 2000), 200.0, 1e-9);
  f.unit = 0x13;  // English linear: inch
  f.unit_exponent = -3;
  EXPECT_NEAR(*field_length_mm(f, 10000), 254.0, 1e-9);
  f.unit = 0x33;  // inch^3: not a length
  EXPECT_FALSE(field_length_mm(f, 2048));
  f.unit = 0x14;  // degrees
  EXPECT_FALSE(field_length_mm(f, 1));
}

}  // namespace
}  // namespace inkshape::host
