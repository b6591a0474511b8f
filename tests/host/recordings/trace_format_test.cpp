#include <gtest/gtest.h>

#include "inkshape/host/recordings/recording.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

TEST(TraceFormat, Detection) {
  EXPECT_EQ(detect_trace_format(test::read_file("hid/recordings/whd_wacom_penpartner.hid.txt")),
            TraceFormat::hid_recorder);
  EXPECT_EQ(detect_trace_format(test::read_file("hid/recordings/digimend_kye_gpen_560_hid_tip.usbhid-dump.txt")),
            TraceFormat::usbhid_dump);
  EXPECT_EQ(detect_trace_format("E: 0.078665 0001 0140 0001 # EV_KEY / BTN_TOOL_PEN 1\n"), TraceFormat::evemu);
  EXPECT_EQ(detect_trace_format("/dev/input/event9  1.000000 EV_ABS ABS_X 0x00001CFE\n"), TraceFormat::evdev_dump);
  EXPECT_EQ(detect_trace_format("# libinput record\nversion: 1\n"), TraceFormat::libinput_record);
  EXPECT_EQ(detect_trace_format("version: 1\nndevices: 1\n"), TraceFormat::libinput_record);
  EXPECT_EQ(detect_trace_format("hello\n"), TraceFormat::unknown);
}

TEST(TraceFormat, ARecordingWithoutAPenSaysSo) {
  auto r = parse_trace("# EVEMU 1.3\nN: pen\n");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("evemu recording sends no ABS_X and ABS_Y: not a pen"), std::string::npos);
  auto y = parse_trace("# libinput record\nversion: 1\ndevices: []\n");
  ASSERT_FALSE(y);
  EXPECT_NE(y.error().message.find("libinput record recording: the libinput recording has no devices"),
            std::string::npos);
}

TEST(TraceFormat, AnUnknownFormatListsTheKnownOnes) {
  auto r = parse_trace("hello\n");
  ASSERT_FALSE(r);
  for (const char* name : {"hid-recorder", "usbhid-dump", "evemu", "evdev-dump", "libinput record"})
    EXPECT_NE(r.error().message.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace inkshape::host
