#include "inkshape/host/pen/pen_pipeline.h"

#include <gtest/gtest.h>

#include "inkshape/device_proto/firmware.h"
#include "inkshape/device_proto/report_descriptor.h"

#include "scripted_strokes.h"

namespace inkshape::host {
namespace {

using device_proto::ScriptSegment;

// A hover in, a stroke with a barrel click before it, a hover out (device_proto's script model).
constexpr ScriptSegment kScript[] = {
    {20, 20, 20, 20, 20, 100},
    {30, 20, 20, 25, 20, 5, 0, 0, 0, 0, 0, 0, 0, true},
    {30, 25, 20, 25, 20, 5},
    {80, 25, 20, 70, 40, 0, 0.3f, 0.8f},
    {30, 70, 40, 70, 40, 5},
    {30, 70, 40, 70, 40, 100},
};
constexpr std::uint32_t kPeriodUs = 5000;  // the firmware's 200 Hz

DeviceInfo reference_tablet() {
  DeviceInfo d;
  d.name = device_proto::kProductName;
  d.vendor_id = device_proto::kVendorId;
  d.product_id = device_proto::kProductId;
  const auto descriptor = device_proto::report_descriptor();
  d.report_descriptor.assign(descriptor.begin(), descriptor.end());
  return d;
}

NormalizerConfig script_canvas() {
  NormalizerConfig c;
  c.canvas = {test::kScriptCanvasWidth, test::kScriptCanvasHeight};
  return c;
}

/// The script as the firmware reports it, each report fed to the pipeline.
std::vector<StrokeEvent> play(PenPipeline& pipeline) {
  device_proto::Firmware firmware;
  std::vector<StrokeEvent> events;
  for (std::uint32_t t = 0; t < device_proto::script_duration_us(kScript); t += kPeriodUs) {
    std::uint8_t report[64];
    std::size_t n = 0;
    EXPECT_EQ(firmware.sample(device_proto::script_pen_at(kScript, t), report, &n), device_proto::Status::ok);
    if (n > 0) {
      EXPECT_TRUE(pipeline.feed({report, n}, t * 1e-6, events));
    }
  }
  return events;
}

// The oracle is the script itself: the decoded stroke is where the scripted pen was, with the
// pressure the firmware encoded, and the events are the script's.
TEST(PenPipeline, TheFirmwaresReportsBecomeTheScriptedStroke) {
  auto pipeline = PenPipeline::create(reference_tablet(), {}, script_canvas());
  ASSERT_TRUE(pipeline) << pipeline.error().message;
  const auto events = play(*pipeline);
  std::vector<core::Stroke> strokes;
  for (const StrokeEvent& e : events)
    if (e.type == StrokeEvent::Type::ended) strokes.push_back(e.stroke);
  const auto want = test::scripted_strokes(kScript, kPeriodUs);
  ASSERT_EQ(strokes.size(), want.size());
  test::expect_stroke_is_scripted(strokes[0], want[0], "the stroke");
  EXPECT_EQ(test::event_names(events), test::scripted_events(kScript, kPeriodUs));
  EXPECT_EQ(pipeline->stats().bad_reports, 0u);
}

TEST(PenPipeline, AMalformedReportIsAnErrorAndChangesNothing) {
  auto pipeline = PenPipeline::create(reference_tablet(), {}, script_canvas());
  ASSERT_TRUE(pipeline);
  std::vector<StrokeEvent> events;
  const std::uint8_t short_report[] = {device_proto::kPenReportId, 0x01};
  EXPECT_FALSE(pipeline->feed(short_report, 0.0, events));
  EXPECT_TRUE(events.empty());
  EXPECT_EQ(pipeline->stats().bad_reports, 1u);
  const auto played = play(*pipeline);  // and the stroke after it is whole
  EXPECT_EQ(test::event_names(played), test::scripted_events(kScript, kPeriodUs));
}

TEST(PenPipeline, ALostDeviceCancelsTheStrokeInProgress) {
  auto pipeline = PenPipeline::create(reference_tablet(), {}, script_canvas());
  ASSERT_TRUE(pipeline);
  device_proto::Firmware firmware;
  std::vector<StrokeEvent> events;
  for (std::uint32_t t = 0; t < 120'000; t += kPeriodUs) {  // into the stroke, not out of it
    std::uint8_t report[64];
    std::size_t n = 0;
    (void)firmware.sample(device_proto::script_pen_at(kScript, t), report, &n);
    if (n > 0) (void)pipeline->feed({report, n}, t * 1e-6, events);
  }
  ASSERT_FALSE(events.empty());
  ASSERT_EQ(events.back().type, StrokeEvent::Type::moved);
  const std::size_t before = events.size();
  pipeline->device_lost(events);
  std::vector<StrokeEvent::Type> after;
  for (std::size_t i = before; i < events.size(); ++i) after.push_back(events[i].type);
  EXPECT_EQ(after, (std::vector{StrokeEvent::Type::cancelled, StrokeEvent::Type::proximity_out}));
  EXPECT_GE(events[before].stroke.points.size(), 5u);  // what was drawn is kept in the cancel
}

TEST(PenPipeline, ADeviceWithoutAPenIsRefusedByName) {
  DeviceInfo keyboard;
  keyboard.name = "keyboard";
  keyboard.report_descriptor = {0x05, 0x01, 0x09, 0x06, 0xa1, 0x01, 0x05, 0x07, 0x19, 0xe0, 0x29, 0xe7,
                                0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x08, 0x81, 0x02, 0xc0};
  auto pipeline = PenPipeline::create(keyboard, {}, script_canvas());
  ASSERT_FALSE(pipeline);
  EXPECT_FALSE(pipeline.error().message.empty());
  DeviceInfo nothing;
  EXPECT_FALSE(PenPipeline::create(nothing, {}, script_canvas()));
}

}  // namespace
}  // namespace inkshape::host
