#include "inkshape/host/hidapi/uclogic_init.h"

#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "inkshape/host/pen/pen_pipeline.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

// A UsbControl that answers from a DIGImend uclogic-probe dump ("S <index> <bytes...>" lines).
class ProbeDump final : public UsbControl {
 public:
  explicit ProbeDump(const std::string& file) {
    std::istringstream in(test::read_file("hid/uclogic_probe/" + file));
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("S ", 0) != 0) continue;
      std::istringstream ls(line.substr(2));
      std::string idx, b;
      ls >> idx;
      std::vector<std::uint8_t> bytes;
      while (ls >> b) bytes.push_back(static_cast<std::uint8_t>(std::stoul(b, nullptr, 16)));
      strings_[static_cast<std::uint8_t>(std::stoul(idx, nullptr, 16))] = bytes;
    }
  }
  Expected<std::vector<std::uint8_t>> string_descriptor(std::uint8_t index) override {
    auto it = strings_.find(index);
    if (it == strings_.end()) return make_error("LIBUSB_ERROR_PIPE");
    return it->second;
  }
  Expected<std::vector<std::uint8_t>> report_descriptor(int) override { return make_error("not captured"); }

 private:
  std::map<std::uint8_t, std::vector<std::uint8_t>> strings_;
};

// NORMALIZER_FACTS C: HS610 "S C8 13 03 70 C6 00 06 7C 00 FF 1F D8 13" = X 50800, Y 31750,
// pressure 8191, 5080 lpi (OpenTabletDriver's HS610.json agrees).
TEST(Uclogic, V2ParamsOfTheHs610) {
  ProbeDump usb("digimend_huion_hs610_probe.txt");
  auto p = uclogic_init(usb, UclogicInit::v2);
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_EQ(p->x_max, 50800u);
  EXPECT_EQ(p->y_max, 31750u);
  EXPECT_EQ(p->pressure_max, 8191);
  EXPECT_EQ(p->resolution_lpi, 5080);
  EXPECT_NEAR(p->width_mm(), 254.0, 1e-9);
  EXPECT_NEAR(p->height_mm(), 158.75, 1e-9);
}

// H610 "S 64 0E 03 40 9C A8 61 03 00 FF 07 A0 0F": X 40000, Y 25000, pressure 2047, 4000 lpi.
TEST(Uclogic, V1ParamsOfTheH610) {
  ProbeDump usb("digimend_huion_h610_probe2.txt");
  auto p = uclogic_init(usb, UclogicInit::v1);
  ASSERT_TRUE(p) << p.error().message;
  EXPECT_EQ(p->x_max, 40000u);
  EXPECT_EQ(p->y_max, 25000u);
  EXPECT_EQ(p->pressure_max, 2047);
  EXPECT_EQ(p->resolution_lpi, 4000);
}

// The XP-Pen Deco 03 answers 0xC8 with its firmware name: the catch-all string, not parameters.
TEST(Uclogic, TextAnswerIsRejected) {
  ProbeDump usb("digimend_xppen_deco_03_probe.txt");
  auto p = uclogic_init(usb, UclogicInit::v2);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().message.find("only text"), std::string::npos);
  auto v1 = uclogic_init(usb, UclogicInit::v1);  // its 0x64 does hold v1 parameters
  ASSERT_TRUE(v1) << v1.error().message;
  EXPECT_EQ(v1->pressure_max, 8191);
}

TEST(Uclogic, EveryProbeDumpGivesParamsOrAClearError) {
  for (const std::string& f : test::files_in("hid/uclogic_probe", ".txt")) {
    ProbeDump usb(f);
    for (UclogicInit proto : {UclogicInit::v1, UclogicInit::v2}) {
      auto p = uclogic_init(usb, proto);
      if (p) {
        EXPECT_GT(p->x_max, 1000u) << f;
        EXPECT_GT(p->y_max, 1000u) << f;
        EXPECT_GE(p->pressure_max, 255) << f;
      } else {
        EXPECT_NE(p.error().message.find("uclogic"), std::string::npos) << f;
      }
    }
  }
}

// A quirk with deliberately wrong ranges: the tablet's answer at open must replace them.
std::vector<Quirk> native_mode_quirk(const char* protocol) {
  auto q = parse_quirks(
      std::string("[Test native mode]\nMatchVidPid=256c:006d\nUclogicInit=") + protocol +
          "\nReportLayout=id=8 bytes=12 in_range=1.7 tip=1.0 x=2:16:0:1000 y=4:16:0:1000 pressure=6:16:0:255\n",
      "test.quirks");
  if (!q) throw std::runtime_error(q.error().message);
  return *q;
}

DeviceInfo hs610_vendor_interface() {
  DeviceInfo d;
  d.name = "HUION HS610";
  d.vendor_id = 0x256c;
  d.product_id = 0x006d;
  d.report_descriptor = test::descriptor("digimend_huion_hs610_if0_vendor.hex");
  return d;
}

TEST(Uclogic, InitializationAtOpenFeedsTheRealRangesToTheLayout) {
  const auto quirks = native_mode_quirk("v2");
  DeviceInfo d = hs610_vendor_interface();
  int opened = 0;
  const Expected<void> s = initialize_uclogic_device(
      d, quirks, [&](std::uint16_t vid, std::uint16_t pid) -> Expected<std::unique_ptr<UsbControl>> {
        ++opened;
        EXPECT_EQ(vid, 0x256c);
        EXPECT_EQ(pid, 0x006d);
        return std::unique_ptr<UsbControl>(new ProbeDump("digimend_huion_hs610_probe.txt"));
      });
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(opened, 1);
  ASSERT_EQ(d.vendor_params.size(), 0x13u);  // "S C8 13 03 ...": bLength 19

  auto r = resolve_device(d, quirks, {});
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->layout.reports.size(), 1u);
  const PenReportLayout& l = r->layout.reports[0];
  EXPECT_EQ(l.x->logical_max, 50800);
  EXPECT_EQ(l.y->logical_max, 31750);
  EXPECT_EQ(l.pressure->logical_max, 8191);
  EXPECT_NEAR(*l.x->physical_max, 254.0, 1e-9);
}

TEST(Uclogic, NoQuirkMeansNoInitialization) {
  DeviceInfo d = hs610_vendor_interface();
  d.vendor_id = 0x1234;
  bool opened = false;
  const Expected<void> s = initialize_uclogic_device(
      d, native_mode_quirk("v2"), [&](std::uint16_t, std::uint16_t) -> Expected<std::unique_ptr<UsbControl>> {
        opened = true;
        return make_error("unexpected");
      });
  EXPECT_TRUE(s);
  EXPECT_FALSE(opened);
  EXPECT_TRUE(d.vendor_params.empty());
}

TEST(Uclogic, UnreachableDeviceKeepsTheQuirkRanges) {
  const auto quirks = native_mode_quirk("v2");
  DeviceInfo d = hs610_vendor_interface();
  const Expected<void> s =
      initialize_uclogic_device(d, quirks, [](std::uint16_t, std::uint16_t) -> Expected<std::unique_ptr<UsbControl>> {
        return make_error("LIBUSB_ERROR_ACCESS");
      });
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("HUION HS610"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("LIBUSB_ERROR_ACCESS"), std::string::npos);
  auto r = resolve_device(d, quirks, {});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->layout.reports[0].x->logical_max, 1000);
}

// The XP-Pen Deco 03 answers any index with its name: the quirk's ranges stay, and it is said.
TEST(Uclogic, TextAnswerIsIgnoredAndSaid) {
  const auto quirks = native_mode_quirk("v2");
  DeviceInfo d = hs610_vendor_interface();
  ASSERT_TRUE(
      initialize_uclogic_device(d, quirks, [](std::uint16_t, std::uint16_t) -> Expected<std::unique_ptr<UsbControl>> {
        return std::unique_ptr<UsbControl>(new ProbeDump("digimend_xppen_deco_03_probe.txt"));
      }));
  auto r = resolve_device(d, quirks, {});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->layout.reports[0].x->logical_max, 1000);
  bool said = false;
  for (const auto& q : r->quirks_applied) said = said || q.find("uclogic parameters ignored") != std::string::npos;
  EXPECT_TRUE(said);
}

// No tablet here: the libusb path must say so, not crash.
TEST(Uclogic, NoDeviceFailsClearly) {
  auto usb = open_usb_control(0x256c, 0x006d);
  if (usb) GTEST_SKIP() << "a Huion HS610 is connected";
  EXPECT_NE(usb.error().message.find("256c:006d"), std::string::npos) << usb.error().message;
}

}  // namespace
}  // namespace inkshape::host
