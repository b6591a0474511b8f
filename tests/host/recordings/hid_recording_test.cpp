#include <algorithm>
#include <regex>

#include <gtest/gtest.h>

#include "inkshape/host/recordings/recording.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

TEST(HidRecording, OldToolUnpaddedTimestamps) {
  auto r = parse_hid_recording(test::read_file("hid/recordings/whd_wacom_penpartner.hid.txt"));
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->devices.size(), 1u);
  EXPECT_EQ(r->devices[0].vendor_id, 0x056a);
  EXPECT_EQ(r->devices[0].product_id, 0x0061);
  EXPECT_EQ(r->devices[0].descriptor.size(), 110u);
  EXPECT_EQ(r->devices[0].phys, "usb-0000:00:1d.0-1.8/input0");
  EXPECT_EQ(r->events.size(), 874u);
  EXPECT_EQ(r->events[1].time_us, 7978);  // "0.007978": seconds and microseconds, not a float
  EXPECT_NEAR(r->duration_s(), 12.688, 0.001);
}

TEST(HidRecording, SeveralDevices) {
  auto r = parse_hid_recording(test::read_file("hid/recordings/kernel_huion_kamvas13gen3_firmware_examples.hid.txt"));
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->devices.size(), 2u);
  EXPECT_EQ(r->devices[0].descriptor.size(), 368u);
  EXPECT_EQ(r->devices[1].descriptor.size(), 108u);
  std::size_t on1 = 0;
  for (const auto& e : r->events) on1 += e.device == 1;
  EXPECT_GT(on1, 0u);
  EXPECT_EQ(r->events.size(), 72u);
}

// Re-wrapped copies glue hex pairs ("7501"); the byte count still has to match.
TEST(HidRecording, GluedBytesAndSeveralDescriptorsWithoutD) {
  auto r = parse_hid_recording(test::read_file("hid/recordings/kernel_huion_inspiroy2s_rdesc_only_malformed.hid.txt"));
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->devices.size(), 3u);
  EXPECT_EQ(r->devices[0].descriptor.size(), 18u);
  EXPECT_EQ(r->devices[1].descriptor.size(), 93u);
  EXPECT_EQ(r->devices[1].descriptor, test::descriptor("whd_huion_inspiroy2s_pen_256c_0066.hex"));
  EXPECT_EQ(r->devices[2].descriptor.size(), 65u);
  EXPECT_EQ(r->devices[2].name, "HUION Huion Tablet_H641P");
  EXPECT_TRUE(r->events.empty());
}

TEST(HidRecording, CommentsThatLookLikeEvents) {
  auto r = parse_hid_recording(test::read_file("hid/recordings/lkml_wacom_aes_eraser_prox_fragment.hid.txt"));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->events.size(), 3u);
  EXPECT_TRUE(r->devices[0].descriptor.empty());
}

TEST(HidRecording, DescriptorOnly) {
  auto r = parse_hid_recording(test::read_file("hid/recordings/whd_wacom_inkling.hid.txt"));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->devices[0].descriptor.size(), 215u);
  EXPECT_TRUE(r->events.empty());
}

TEST(HidRecording, WriteThenReadIsIdentity) {
  // Also captures without a descriptor (a fragment, a usbhid-dump of reports): no R: line is
  // written for them, and the file still reads back (the fuzz target found "R: 0" did not).
  for (const char* f :
       {"whd_wacom_penpartner.hid.txt", "kernel_huion_kamvas13gen3_firmware_examples.hid.txt",
        "lkml_wacom_aes_eraser_prox_fragment.hid.txt", "digimend_huion_h610_pen_pressure.usbhid-dump.txt"}) {
    SCOPED_TRACE(f);
    auto a = parse_trace(test::read_file(std::string("hid/recordings/") + f));
    ASSERT_TRUE(a);
    // hand-assembled files go back in time; the writer keeps what it is given
    for (auto& e : a->events) e.time_us = std::max<std::int64_t>(e.time_us, 0);
    const std::string text = write_hid_recording(*a);
    auto b = parse_hid_recording(text);
    ASSERT_TRUE(b) << b.error().message;
    ASSERT_EQ(a->devices.size(), b->devices.size());
    for (std::size_t i = 0; i < a->devices.size(); ++i) {
      EXPECT_EQ(a->devices[i].descriptor, b->devices[i].descriptor);
      EXPECT_EQ(a->devices[i].name, b->devices[i].name);
      EXPECT_EQ(a->devices[i].vendor_id, b->devices[i].vendor_id);
    }
    ASSERT_EQ(a->events.size(), b->events.size());
    for (std::size_t i = 0; i < a->events.size(); ++i) {
      EXPECT_EQ(a->events[i].bytes, b->events[i].bytes);
      EXPECT_EQ(a->events[i].time_us, b->events[i].time_us);
      EXPECT_EQ(a->events[i].device, b->events[i].device);
    }
    EXPECT_TRUE(std::regex_search(text, std::regex("\nE: [0-9]{6}\\.[0-9]{6} [0-9]+ ")));  // hid-tools' %06d.%06d
  }
}

TEST(HidRecording, AtMost256Devices) {
  std::string text;
  for (int i = 0; i < 256; ++i) text += "R: 2 c0 c0\n";
  ASSERT_TRUE(parse_hid_recording(text));
  auto r = parse_hid_recording(text + "R: 2 c0 c0\n");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("line 257"), std::string::npos) << r.error().message;
}

TEST(HidRecording, UnpaddedIdsAndUnknownTags) {
  auto r = parse_hid_recording("R: 2 c0 c0\nN: x\nI: 3 256c 69\nZ: future tag\nE: 1.5 2 01 02\n");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->devices[0].product_id, 0x69);
  EXPECT_EQ(r->events[0].time_us, 1500000);  // "1.5": five tenths, as hid-replay meant it
}

TEST(HidRecording, BadLinesNameTheirLine) {
  const std::pair<const char*, const char*> bad[] = {
      {"R: 2 05 0d\nN: x\nI: 3 1 2\nE: 0.000001 3 01 02\n", "line 4"},
      {"R: 2 05 0d\nE: 0.000001 2 01 0z\n", "line 2"},
      {"R: 2 05 0d\nE: 000001 2 01 02\n", "line 2"},
      {"R: 2 05 0d\nE: 0.0000001 2 01 02\n", "line 2"},
      {"R: 3 05 0d\n", "line 1"},
      {"R: 2 05 0d\nthis is garbage\n", "line 2"},
      {"R: 2 05 0d\nE: 0.000001 2 01 0", "line 2"},
      {"I: 3 zz\n", "line 1"},
      {"D: 0\nR: 2 05 0d\nE: 0.000001 1 01\nD: 7\n", "line 4"},
      {"# only a comment\n", "no R:"},
  };
  for (const auto& [text, where] : bad) {
    auto r = parse_hid_recording(text);
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.error().message.find(where), std::string::npos) << r.error().message;
  }
}

TEST(HidRecording, EveryTruncationIsAnErrorOrAValidPrefix) {
  const std::string text = test::read_file("hid/recordings/kernel_huion_kamvas13gen3_vendor_examples.hid.txt");
  for (std::size_t n = 0; n < text.size(); n += 7) (void)parse_hid_recording(std::string_view(text).substr(0, n));
}

}  // namespace
}  // namespace inkshape::host
