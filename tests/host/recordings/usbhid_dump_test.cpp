#include <gtest/gtest.h>

#include "inkshape/host/recordings/recording.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

TEST(UsbhidDump, NewAndOldHeaders) {
  auto a =
      parse_usbhid_dump(test::read_file("hid/recordings/digimend_huion_hs610_firmware_pen_pressure.usbhid-dump.txt"));
  ASSERT_TRUE(a) << a.error().message;
  ASSERT_EQ(a->devices.size(), 1u);
  EXPECT_EQ(a->devices[0].interface, 1);
  EXPECT_EQ(a->events.size(), 1327u);
  EXPECT_EQ(a->events[0].time_us, 0);
  EXPECT_EQ(a->events[1].time_us, 3985);  // 1556676434.017049 - .013064
  EXPECT_EQ(a->events[0].bytes.size(), 10u);
  EXPECT_NEAR(a->duration_s(), 6.006, 0.001);
  auto b = parse_usbhid_dump(test::read_file("hid/recordings/digimend_kye_gpen_560_hid_tip.usbhid-dump.txt"));
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_EQ(b->devices[0].interface, 0);
  EXPECT_EQ(b->events.size(), 1028u);
}

TEST(UsbhidDump, DescriptorBlocks) {
  auto r = parse_usbhid_dump(
      "001:005:001:DESCRIPTOR  1579726581.187235\n 05 0D 09 02 A1 01\n C0\n\n001:005:001:STREAM  1579726582.000000\n "
      "0A 00\n\n");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->devices[0].descriptor, (std::vector<std::uint8_t>{0x05, 0x0D, 0x09, 0x02, 0xA1, 0x01, 0xC0}));
  EXPECT_EQ(r->events.size(), 1u);
}

TEST(UsbhidDump, BadInputNamesTheLine) {
  for (const auto& [text, where] : std::vector<std::pair<std::string, std::string>>{
           {"001:005:001:STREAM 1.0\n 0A ZZ\n", "line 2"},
           {" 0A 00\n", "line 1"},
           {"hello\n", "line 1"},
           {"001:005:001:STREAM 1.0\n\n", "line 1"},
           // seconds that overflow microseconds (found by the fuzz target): not a header
           {"001:005:001:STREAM 99999999999999999999.0\n 0A\n", "line 1"},
       }) {
    auto r = parse_usbhid_dump(text);
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.error().message.find(where), std::string::npos) << r.error().message;
  }
}

TEST(UsbhidDump, EpochSecondsAndNanosecondFractions) {
  auto r = parse_usbhid_dump(
      "001:005:001:STREAM 1700000000.123456789\n 0A 01\n\n"
      "001:005:001:STREAM 1700000001.5\n 0A 02\n");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->events.size(), 2u);
  EXPECT_EQ(r->events[1].time_us - r->events[0].time_us, 1500000 - 123456);
}

}  // namespace
}  // namespace inkshape::host
