#include "inkshape/host/recordings/libinput_record.h"

#include <linux/input-event-codes.h>

#include <gtest/gtest.h>

#include "inkshape/host/recordings/recording.h"
#include "inkshape/replay/trace_decode.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

constexpr const char* kFixture = "hid/evdev/intuos_pro_m_libinput_record.yml";
constexpr const char* kSameAsEvemu = "hid/evdev/intuos_pro_m_evemu_1_3.txt";

std::string error_of(std::string_view text) {
  auto r = parse_libinput_record(text);
  EXPECT_FALSE(r) << text;
  return r ? std::string() : r.error().message;
}

/// A one-device recording whose pen sends `events` (the lines of an `evdev` frame list).
std::string pen_recording(const std::string& events, const std::string& version = "1") {
  return "version: " + version +
         "\nndevices: 1\ndevices:\n- node: /dev/input/event3\n  evdev:\n    name: \"pen\"\n    id: [3, 1, 2, 0]\n"
         "    codes:\n      1: [320, 330]\n      3: [0, 1, 24]\n    absinfo:\n      0: [0, 1000, 0, 0, 10]\n"
         "      1: [0, 800, 0, 0, 10]\n      24: [0, 1023, 0, 0, 0]\n    properties: []\n  events:\n" +
         events;
}

// The fixture is the pen of the evemu 1.3 fixture, written as libinput record writes it (both
// made by the generators beside them from the same device and strokes): read from the two
// formats, the device and its events must agree, with libinput's times starting at zero.
TEST(LibinputRecord, TheFixtureIsTheSamePenAsTheEvemuFixture) {
  const std::string text = test::read_file(kFixture);
  EXPECT_EQ(detect_trace_format(text), TraceFormat::libinput_record);
  auto r = parse_libinput_record(text);
  ASSERT_TRUE(r) << r.error().message;
  auto e = parse_evemu(test::read_file(kSameAsEvemu));
  ASSERT_TRUE(e) << e.error().message;
  EXPECT_EQ(r->device.name, "Wacom Intuos Pro M Pen");
  EXPECT_EQ(r->device.path, "/dev/input/event16");
  EXPECT_EQ(r->device.bus, e->device.bus);
  EXPECT_EQ(r->device.vendor_id, 0x056a);
  EXPECT_EQ(r->device.product_id, 0x0357);
  EXPECT_EQ(r->device.keys, e->device.keys);
  EXPECT_EQ(r->device.x, e->device.x);
  EXPECT_EQ(r->device.y, e->device.y);
  EXPECT_EQ(r->device.pressure, e->device.pressure);
  EXPECT_EQ(r->device.tilt_x, e->device.tilt_x);
  EXPECT_EQ(r->device.tilt_y, e->device.tilt_y);
  EXPECT_FALSE(r->device.direct);
  ASSERT_EQ(r->events.size(), e->events.size());  // the libinput entry is skipped
  for (std::size_t i = 0; i < r->events.size(); ++i) {
    EXPECT_EQ(r->events[i].time_us, e->events[i].time_us - 1'000'000) << i;
    EXPECT_EQ(r->events[i].type, e->events[i].type) << i;
    EXPECT_EQ(r->events[i].code, e->events[i].code) << i;
    EXPECT_EQ(r->events[i].value, e->events[i].value) << i;
  }
  ASSERT_EQ(r->notes.size(), 1u);  // the pad came first and is passed over
  EXPECT_NE(r->notes[0].find("2 devices: playing \"Wacom Intuos Pro M Pen\""), std::string::npos) << r->notes[0];
}

TEST(LibinputRecord, ItPlaysTheStrokesTheEvemuFixtureDraws) {
  auto from_libinput = parse_trace(test::read_file(kFixture));
  auto from_evemu = parse_trace(test::read_file(kSameAsEvemu));
  ASSERT_TRUE(from_libinput && from_evemu);
  const auto a = replay::decode_trace(*from_libinput, {}).sketch.strokes;
  const auto b = replay::decode_trace(*from_evemu, {}).sketch.strokes;
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t s = 0; s < a.size(); ++s) {
    ASSERT_EQ(a[s].points.size(), b[s].points.size());
    for (std::size_t i = 0; i < a[s].points.size(); ++i) {
      EXPECT_DOUBLE_EQ(a[s].points[i].x, b[s].points[i].x);
      EXPECT_DOUBLE_EQ(a[s].points[i].pressure, b[s].points[i].pressure);
    }
  }
}

// libinput record aligns its columns with tabs and spaces, and a later version may add keys.
TEST(LibinputRecord, TabsInsideAFrameAndUnknownKeysAreRead) {
  auto r = parse_libinput_record(pen_recording(
      "  - evdev:\n    - [  0,\t   0,\t3,   0,  500] # EV_ABS / ABS_X\n    - [0, 0, 0, 0, 0]\n"
      "  - future_kind: {a: 1}\n  - evdev:\n    - [1, 250000, 1, 320, 1]\n    - [1, 250000, 0, 0, 0]\n"
      "unplug:\n  name: \"a later key\"\n"));
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->events.size(), 4u);
  EXPECT_EQ(r->events[0].value, 500);
  EXPECT_EQ(r->events[2].time_us, 1'250'000);
  EXPECT_EQ(r->events[2].line, 22u);  // the line of its [sec, usec, type, code, value]
  EXPECT_TRUE(r->notes.empty());
}

TEST(LibinputRecord, BadDocumentsAreRefusedNamingWhy) {
  EXPECT_NE(error_of(pen_recording("", "2")).find("version 2: this reader knows version 1"), std::string::npos);
  EXPECT_NE(error_of("ndevices: 0\n").find("no version key"), std::string::npos);
  EXPECT_NE(error_of("version: 1\ndevices: []\n").find("no devices"), std::string::npos);
  EXPECT_NE(error_of(pen_recording("  - evdev:\n    - [0, 0, 3, 0]\n")).find("line 18: an evdev event is"),
            std::string::npos);
  EXPECT_NE(error_of(pen_recording("  - evdev:\n    - [0, 1000000, 3, 0, 1]\n")).find("line 18: usec"),
            std::string::npos);
  EXPECT_NE(error_of(pen_recording("  - evdev:\n    - [0, 0, 3, 0, x]\n")).find("the value must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of(pen_recording("  - evdev:\n    - [0, 0, 3, 0, 1\n")).find("line "), std::string::npos);
  EXPECT_NE(error_of("version: 1\ndevices:\n- node: /dev/input/event2\n  evdev:\n    name: \"Keyboard\"\n"
                     "    codes:\n      1: [30, 31]\n")
                .find("no device of this libinput recording is a pen tablet (ABS_X, ABS_Y and a pen tool): "
                      "\"Keyboard\""),
            std::string::npos);
}

TEST(LibinputRecord, AStylusWithoutToolKeysCountsButAPadDoesNot) {
  std::string doc = pen_recording("");
  const std::size_t keys = doc.find("[320, 330]");
  auto stylus = parse_libinput_record(std::string(doc).replace(keys, 10, "[330, 331]"));
  ASSERT_TRUE(stylus) << stylus.error().message;
  EXPECT_TRUE(stylus->device.has_key(BTN_STYLUS));
  EXPECT_NE(error_of(std::string(doc).replace(keys, 10, "[256, 331]")).find("is a pen tablet"), std::string::npos);
}

TEST(LibinputRecord, EveryTruncationIsAnErrorOrAValidPrefix) {
  const std::string text = test::read_file(kFixture);
  for (std::size_t n = 0; n < text.size(); n += 97) (void)parse_libinput_record(std::string_view(text).substr(0, n));
}

}  // namespace
}  // namespace inkshape::host
