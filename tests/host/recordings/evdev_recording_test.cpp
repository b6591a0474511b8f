#include "inkshape/host/recordings/evdev_recording.h"

#include <algorithm>
#include <linux/input-event-codes.h>

#include <gtest/gtest.h>

#include "inkshape/replay/trace_decode.h"

#include "test_data.h"

namespace inkshape::host {
namespace {

Recording trace_of(const std::string& rel) {
  auto rec = parse_trace(test::read_file(rel));
  EXPECT_TRUE(rec) << rec.error().message;
  return rec ? *rec : Recording{};
}

replay::TraceDecode decoded(const Recording& rec) { return replay::decode_trace(rec, {}); }

TEST(EvdevRecording, TheCintiqFragmentIsReadFromEvemusDescription) {
  const std::string text = test::read_file("hid/evdev/wacom_cintiq24hd_evemu_fragment.txt");
  EXPECT_EQ(detect_trace_format(text), TraceFormat::evemu);
  auto r = parse_evemu(text);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->device.name, "Wacom Cintiq 24HD touch Pen");
  EXPECT_EQ(r->device.vendor_id, 0x056a);
  EXPECT_EQ(r->device.product_id, 0x00f8);
  ASSERT_TRUE(r->device.x && r->device.y);
  EXPECT_EQ(*r->device.x, (EvdevAxis{200, 104280, 200, 0}));
  EXPECT_EQ(*r->device.y, (EvdevAxis{200, 65400, 200, 0}));
  EXPECT_TRUE(r->device.has_key(BTN_TOOL_RUBBER));
  EXPECT_TRUE(r->device.has_key(BTN_STYLUS2));
  EXPECT_TRUE(r->device.is_pen_tablet());
  EXPECT_EQ(r->events.size(), 27u);
  EXPECT_EQ(r->events.back().time_us, 22000);
}

// A whole evemu-record 1.3 recording, every line kind of the format (the description, N: I: P:
// B: A: L: S: and E:, made by make_evemu_1_3_fixture.py): the device as its B: and A: lines
// declare it, and the two strokes it draws.
TEST(EvdevRecording, AWholeEvemu13RecordingIsReadWithEveryLineKind) {
  const std::string text = test::read_file("hid/evdev/intuos_pro_m_evemu_1_3.txt");
  EXPECT_EQ(detect_trace_format(text), TraceFormat::evemu);
  auto r = parse_evemu(text);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->device.name, "Wacom Intuos Pro M Pen");
  EXPECT_EQ(r->device.bus, 0x0003);
  EXPECT_EQ(r->device.vendor_id, 0x056a);
  EXPECT_EQ(r->device.product_id, 0x0357);
  EXPECT_FALSE(r->device.direct);  // INPUT_PROP_POINTER: an opaque tablet
  for (int key : {BTN_TOOL_PEN, BTN_TOOL_RUBBER, BTN_TOOL_AIRBRUSH, BTN_TOUCH, BTN_STYLUS, BTN_STYLUS2, BTN_STYLUS3})
    EXPECT_TRUE(r->device.has_key(static_cast<std::uint16_t>(key))) << key;
  EXPECT_FALSE(r->device.has_key(BTN_LEFT));
  ASSERT_TRUE(r->device.x && r->device.y && r->device.pressure && r->device.tilt_x);
  EXPECT_EQ(*r->device.x, (EvdevAxis{0, 44800, 200, 0}));
  EXPECT_EQ(*r->device.y, (EvdevAxis{0, 29600, 200, 0}));
  EXPECT_EQ(r->device.pressure->maximum, 8191);
  EXPECT_EQ(r->device.tilt_x->minimum, -64);
  EXPECT_EQ(r->events.size(), 506u);
  EXPECT_EQ(r->events.front().time_us, 1'000'000);
  const Recording rec = trace_of("hid/evdev/intuos_pro_m_evemu_1_3.txt");
  EXPECT_TRUE(rec.notes.empty());  // every range is declared
  const auto d = decoded(rec);
  ASSERT_EQ(d.sketch.strokes.size(), 2u);
  for (const core::Stroke& k : d.sketch.strokes) {
    EXPECT_GE(k.points.size(), 30u);
    EXPECT_GT(k.points.back().x, k.points.front().x);  // drawn left to right
  }
  EXPECT_GT(d.sketch.strokes[1].points.front().y, d.sketch.strokes[0].points.front().y);
}

TEST(EvdevRecording, TheCintiqHoversInRangeWithoutAStroke) {
  const Recording rec = trace_of("hid/evdev/wacom_cintiq24hd_evemu_fragment.txt");
  ASSERT_EQ(rec.devices.size(), 1u);
  EXPECT_EQ(rec.events.size(), 4u);  // four SYN_REPORT frames, all in proximity
  EXPECT_EQ(rec.notes.size(), 2u);   // tilt has no range in the shortened description
  const auto d = decoded(rec);
  ASSERT_EQ(d.devices.size(), 1u);
  EXPECT_EQ(d.devices[0].stats.pen_reports, 4u);
  EXPECT_TRUE(d.sketch.strokes.empty());
}

TEST(EvdevRecording, TheKyeDumpIsOnlyHoverWithLightPressure) {
  const std::string text = test::read_file("hid/evdev/digimend_kye_gpen_560_evdev_hover.txt");
  EXPECT_EQ(detect_trace_format(text), TraceFormat::evdev_dump);
  auto r = parse_evdev_dump(text);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->events.size(), 758u);  // 762 lines less the 4 of the header comment
  EXPECT_EQ(r->events.front().time_us, 0);
  EXPECT_EQ(r->events[1].code, ABS_Y);
  EXPECT_EQ(r->events[1].value, 0x143F);
  EXPECT_FALSE(r->device.has_tool_keys());
  const Recording rec = trace_of("hid/evdev/digimend_kye_gpen_560_evdev_hover.txt");
  EXPECT_EQ(rec.events.size(), 226u);  // its 226 SYN frames
  const auto d = decoded(rec);
  EXPECT_EQ(d.devices[0].stats.pen_reports, 226u);
  // Pressure 10..33 of a guessed 1023 (the G-Pen 560's own HID range, tests/data/hid/MANIFEST.md)
  // is the nib's pre-load, not a press.
  EXPECT_TRUE(d.sketch.strokes.empty());
  EXPECT_EQ(d.devices[0].cancelled, 0u);
}

// evdev-dump's times are the wall clock's, which can be set back mid-recording (found by fuzzing:
// times before the first event were negative, and the evemu written from them did not read).
TEST(EvdevRecording, AClockSetBackKeepsTimesInOrderAndSaysSo) {
  auto r = parse_evdev_dump(
      "/dev/input/event9 100.000000 EV_ABS ABS_X 0x00000010\n/dev/input/event9 100.005000 EV_SYN SYN_REPORT 0x0\n"
      "/dev/input/event9 40.000000 EV_ABS ABS_X 0x00000011\n/dev/input/event9 40.005000 EV_SYN SYN_REPORT 0x0\n");
  ASSERT_TRUE(r) << r.error().message;
  std::vector<std::int64_t> times;
  for (const EvdevEvent& e : r->events) times.push_back(e.time_us);
  EXPECT_EQ(times, (std::vector<std::int64_t>{0, 5000, 5000, 5000}));
  ASSERT_EQ(r->notes.size(), 1u);
  EXPECT_NE(r->notes[0].find("line 3: the clock went back"), std::string::npos) << r->notes[0];
  auto back = parse_evemu(write_evemu(*r));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->events.size(), r->events.size());
}

TEST(EvdevRecording, TheNuvisionRubberTakesOverAndTouchesUntilTheFragmentEnds) {
  const Recording rec = trace_of("hid/evdev/nuvision_solo10_evemu_pen_rubber_fragment.txt");
  // Pen in proximity; the pen leaves (forced); the rubber arrives touching.
  EXPECT_EQ(rec.events.size(), 3u);
  const auto d = decoded(rec);
  EXPECT_TRUE(d.sketch.strokes.empty());
  EXPECT_EQ(d.devices[0].cancelled, 1u);  // the eraser stroke the fragment cuts off
}

/// A pen drawn on a Wacom-like node: `strokes` horizontal lines, each hovered into, pressed at
/// 600 of 2047 for 40 frames moving right, lifted and taken away; optionally drawn with the rubber.
EvdevRecording drawn(int strokes, bool rubber = false) {
  EvdevRecording r;
  r.device.name = "drawn pen";
  r.device.vendor_id = 0x056a;
  r.device.product_id = 0x0374;
  r.device.x = EvdevAxis{0, 15200, 100, 0};
  r.device.y = EvdevAxis{0, 9500, 100, 0};
  r.device.pressure = EvdevAxis{0, 2047, 0, 0};
  r.device.tilt_x = EvdevAxis{-64, 63, 57, 0};
  r.device.tilt_y = EvdevAxis{-64, 63, 57, 0};
  r.device.keys = {BTN_TOOL_PEN, BTN_TOOL_RUBBER, BTN_TOUCH, BTN_STYLUS, BTN_STYLUS2};
  std::int64_t t = 0;
  auto ev = [&](int type, int code, int value) {
    r.events.push_back({t, static_cast<std::uint16_t>(type), static_cast<std::uint16_t>(code), value, 0});
  };
  auto frame = [&](int x, int y, int p) {
    ev(EV_ABS, ABS_X, x);
    ev(EV_ABS, ABS_Y, y);
    ev(EV_ABS, ABS_PRESSURE, p);
    ev(EV_SYN, SYN_REPORT, 0);
    t += 5000;
  };
  const int tool = rubber ? BTN_TOOL_RUBBER : BTN_TOOL_PEN;
  for (int s = 0; s < strokes; ++s) {
    const int y = 1500 + 2000 * s;
    ev(EV_KEY, tool, 1);
    for (int i = 0; i < 5; ++i) frame(2000, y, 4);
    ev(EV_KEY, BTN_TOUCH, 1);
    for (int i = 0; i < 40; ++i) frame(2000 + 200 * i, y, 600);
    ev(EV_KEY, BTN_TOUCH, 0);
    for (int i = 0; i < 3; ++i) frame(9800, y, 0);
    ev(EV_KEY, tool, 0);
    ev(EV_SYN, SYN_REPORT, 0);
    t += 200000;
  }
  return r;
}

TEST(EvdevRecording, WrittenEvemuReadsBackTheSameRecording) {
  const EvdevRecording r = drawn(2);
  const std::string text = write_evemu(r);
  EXPECT_EQ(detect_trace_format(text), TraceFormat::evemu);
  auto back = parse_evemu(text);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->device.name, r.device.name);
  EXPECT_EQ(back->device.vendor_id, r.device.vendor_id);
  EXPECT_EQ(back->device.keys, r.device.keys);
  EXPECT_EQ(back->device.x, r.device.x);
  EXPECT_EQ(back->device.pressure, r.device.pressure);
  EXPECT_EQ(back->device.tilt_y, r.device.tilt_y);
  ASSERT_EQ(back->events.size(), r.events.size());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_EQ(back->events[i].time_us, r.events[i].time_us);
    EXPECT_EQ(back->events[i].code, r.events[i].code);
    EXPECT_EQ(back->events[i].value, r.events[i].value);
  }
}

TEST(EvdevRecording, ReplayedDrawingGivesTheStrokesInIt) {
  auto rec = parse_trace(write_evemu(drawn(3)));
  ASSERT_TRUE(rec) << rec.error().message;
  EXPECT_TRUE(rec->notes.empty());
  const auto d = decoded(*rec);
  ASSERT_EQ(d.sketch.strokes.size(), 3u);
  const double w = d.sketch.canvas.width, h = d.sketch.canvas.height;
  for (std::size_t s = 0; s < 3; ++s) {
    const core::Stroke& k = d.sketch.strokes[s];
    EXPECT_EQ(k.tool, core::Tool::pen);
    EXPECT_GE(k.points.size(), 36u);  // the 40 pressed frames, less what the contact hysteresis takes
    for (const auto& p : k.points) {
      EXPECT_GE(p.x, 0);
      EXPECT_LE(p.x, w);
      EXPECT_GE(p.y, 0);
      EXPECT_LE(p.y, h);
      EXPECT_GE(p.pressure, 0);
      EXPECT_LE(p.pressure, 1);
      EXPECT_NEAR(p.y, k.points.front().y, 1e-9);  // drawn level
    }
    EXPECT_GT(k.points.back().x, k.points.front().x);  // drawn left to right
    if (s > 0) {
      EXPECT_GT(k.points.front().y, d.sketch.strokes[s - 1].points.front().y);  // each below the last
    }
    // 600 of 2047 above a nib pre-load of 4, through the default (linear) curve.
    EXPECT_NEAR(k.points[k.points.size() / 2].pressure, (600.0 - 4) / (2047 - 4), 0.02);
  }
  // The three lines are 2000 of 9500 units apart: the canvas keeps the tablet's proportions.
  const double gap = d.sketch.strokes[1].points.front().y - d.sketch.strokes[0].points.front().y;
  const double length = d.sketch.strokes[0].points.back().x - d.sketch.strokes[0].points.front().x;
  const double drawn_length = 200.0 * static_cast<double>(d.sketch.strokes[0].points.size() - 1);
  EXPECT_NEAR(gap / length, 2000.0 / drawn_length, 0.02);
}

TEST(EvdevRecording, TheRubberDrawsEraserStrokes) {
  auto rec = parse_trace(write_evemu(drawn(1, true)));
  ASSERT_TRUE(rec);
  const auto d = decoded(*rec);
  ASSERT_EQ(d.sketch.strokes.size(), 1u);
  EXPECT_EQ(d.sketch.strokes[0].tool, core::Tool::eraser);
}

TEST(EvdevRecording, BadLinesNameTheLine) {
  auto bad_event = parse_evemu("N: pen\nE: 0.000100 0003 0000\n");
  ASSERT_FALSE(bad_event);
  EXPECT_NE(bad_event.error().message.find("line 2"), std::string::npos);
  auto bad_time = parse_evemu("E: 0.1 0003 0000 5\n");
  ASSERT_FALSE(bad_time);
  EXPECT_NE(bad_time.error().message.find("seconds.microseconds"), std::string::npos);
  // Seconds whose microseconds overflow 64 bits (found by fuzzing: undefined behaviour before).
  auto huge_time = parse_evemu("E: 128117783181177831.000000 0003 0000 1\n");
  ASSERT_FALSE(huge_time);
  EXPECT_NE(huge_time.error().message.find("line 1: bad time"), std::string::npos);
  EXPECT_FALSE(parse_evdev_dump("/dev/input/event9 99999999999999.000000 EV_ABS ABS_X 0x00000001\n"));
  auto bad_name = parse_evdev_dump("/dev/input/event9 1.000000 EV_ABS ABS_NOPE 0x00000001\n");
  ASSERT_FALSE(bad_name);
  EXPECT_NE(bad_name.error().message.find("line 1: unknown event EV_ABS ABS_NOPE"), std::string::npos);
  auto bad_value = parse_evdev_dump("/dev/input/event9 1.000000 EV_ABS ABS_X 12\n");
  ASSERT_FALSE(bad_value);
  EXPECT_FALSE(parse_evdev_dump("# only a comment\n"));
  auto no_pen = parse_trace("E: 0.000000 0001 0110 0001\nE: 0.000000 0000 0000 0000\n");  // a mouse button
  ASSERT_FALSE(no_pen);
  EXPECT_NE(no_pen.error().message.find("not a pen"), std::string::npos);
}

TEST(EvdevRecording, MissingRangesAreGuessedAndSaid) {
  EvdevRecording r = drawn(1);
  r.device.x.reset();
  r.device.pressure.reset();
  r.device.tilt_x.reset();
  r.events.push_back({0, EV_ABS, ABS_TILT_X, 5, 0});
  guess_missing_axes(r);
  ASSERT_TRUE(r.device.x && r.device.pressure);
  EXPECT_EQ(r.device.x->minimum, 2000);
  EXPECT_EQ(r.device.x->maximum, 9800);
  EXPECT_EQ(r.device.pressure->maximum, 1023);
  EXPECT_FALSE(r.device.tilt_x);
  EXPECT_EQ(r.notes.size(), 3u);
  r.events.push_back({0, EV_ABS, ABS_PRESSURE, 3000, 0});
  r.device.pressure.reset();
  guess_missing_axes(r);
  EXPECT_EQ(r.device.pressure->maximum, 4095);
}

}  // namespace
}  // namespace inkshape::host
