#include "inkshape/host/serial/serial_pen_source.h"

#include <memory>
#include <unistd.h>

#include <gtest/gtest.h>

#include "inkshape/device_proto/report_descriptor.h"
#include "inkshape/host/pen/pen_pipeline.h"

#include "fake_serial_tablet.h"
#include "fake_tty_tree.h"
#include "scripted_strokes.h"

namespace inkshape::host {
namespace {

using device_proto::ScriptSegment;

// A third of a second: a stroke, a barrel click while hovering, an eraser stroke.
constexpr ScriptSegment kShort[] = {
    {20, 20, 20, 20, 20, 100},
    {30, 20, 20, 25, 20, 5},
    {60, 25, 20, 55, 30, 0, 0.4f, 0.7f},
    {30, 55, 30, 55, 30, 5, 0, 0, 0, 0, 0, 0, 0, true},
    {30, 55, 30, 55, 30, 5},
    {30, 55, 30, 55, 30, 100},
    {30, 60, 60, 60, 60, 4, 0, 0, 0, 0, 0, 0, 0, false, false, true},
    {40, 60, 60, 80, 60, 0, 0.5f, 0.5f, 0, 0, 0, 0, 0, false, false, true},
    {30, 80, 60, 80, 60, 4, 0, 0, 0, 0, 0, 0, 0, false, false, true},
    {30, 80, 60, 80, 60, 100},
};

std::string socket_path(const char* name) {
  return "/tmp/inkshape-serial-" + std::to_string(::getpid()) + "-" + name + ".sock";
}

struct Readout {
  std::vector<StrokeEvent> events;
  std::vector<core::Stroke> strokes;
  std::size_t reports = 0;
  bool lost = false;
};

Readout read_all(SerialPenSource& source) {
  NormalizerConfig config;
  config.canvas = {test::kScriptCanvasWidth, test::kScriptCanvasHeight};
  auto pipeline = PenPipeline::create(source.devices().front(), {}, config);
  EXPECT_TRUE(pipeline) << (pipeline ? "" : pipeline.error().message);
  Readout run;
  for (int i = 0; i < 100000 && !run.lost; ++i) {
    const ReadResult r = source.read(2000);
    if (r.status == ReadResult::Kind::device_lost) run.lost = true;
    if (r.status == ReadResult::Kind::timeout) break;
    if (r.status != ReadResult::Kind::report) continue;
    ++run.reports;
    (void)pipeline->feed(r.report.bytes, r.report.t, run.events);
  }
  for (const StrokeEvent& e : run.events)
    if (e.type == StrokeEvent::Type::ended) run.strokes.push_back(e.stroke);
  return run;
}

void expect_script(const Readout& run, std::uint32_t period_us) {
  const auto want = test::scripted_strokes(kShort, period_us);
  ASSERT_EQ(run.strokes.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    test::expect_stroke_is_scripted(run.strokes[i], want[i], "stroke " + std::to_string(i));
  EXPECT_EQ(test::event_names(run.events), test::scripted_events(kShort, period_us));
}

TEST(SerialPenSource, ReadsTheTabletsIdentityDescriptorAndScriptedStrokes) {
  const std::string path = socket_path("script");
  test::FakeSerialTablet tablet(path, kShort);
  auto source = SerialPenSource::open({.path = path});
  ASSERT_TRUE(source) << source.error().message;
  const DeviceInfo& d = (*source)->devices().front();
  EXPECT_EQ(d.name, device_proto::kProductName);
  EXPECT_EQ(d.vendor_id, device_proto::kVendorId);
  EXPECT_EQ(d.product_id, device_proto::kProductId);
  const auto descriptor = device_proto::report_descriptor();
  EXPECT_EQ(d.report_descriptor, std::vector<std::uint8_t>(descriptor.begin(), descriptor.end()));
  const Readout run = read_all(**source);
  EXPECT_TRUE(run.lost);
  EXPECT_EQ(run.reports, tablet.reports_sent());
  expect_script(run, 1000);
}

TEST(SerialPenSource, SetsTheReportRate) {
  const std::string path = socket_path("rate");
  test::FakeSerialTablet tablet(path, kShort);
  auto source = SerialPenSource::open({.path = path, .report_rate_hz = 500});
  ASSERT_TRUE(source) << source.error().message;
  expect_script(read_all(**source), 2000);
}

TEST(SerialPenSource, ARateTheTabletCannotDoIsRefusedByName) {
  const std::string path = socket_path("badrate");
  test::FakeSerialTablet tablet(path, kShort);
  auto source = SerialPenSource::open({.path = path, .report_rate_hz = 5000});
  ASSERT_FALSE(source);
  EXPECT_NE(source.error().message.find("refused set_feature: value out of range (rates 50-1000 Hz)"),
            std::string::npos)
      << source.error().message;
}

TEST(SerialPenSource, RequestsWhoseAnswersWereLostAreSentAgain) {
  const std::string path = socket_path("retry");
  test::FakeSerialTablet tablet(path, kShort, {.ignore_first_requests = 2});
  auto source = SerialPenSource::open({.path = path, .request_timeout_ms = 50});
  ASSERT_TRUE(source) << source.error().message;
  EXPECT_EQ((*source)->counters().retries, 2u);
  expect_script(read_all(**source), 1000);
}

TEST(SerialPenSource, NoiseBetweenFramesIsSkippedAndCounted) {
  const std::string path = socket_path("noise");
  test::FakeSerialTablet tablet(path, kShort, {.garbage_between_frames = true});
  auto source = SerialPenSource::open({.path = path});
  ASSERT_TRUE(source) << source.error().message;
  const Readout run = read_all(**source);
  EXPECT_EQ(run.reports, tablet.reports_sent());
  expect_script(run, 1000);
  const SerialLinkCounters c = (*source)->counters();
  EXPECT_GE(c.frames.garbage_bytes, run.reports);
  EXPECT_GE(c.frames.bad_lengths + c.frames.crc_errors, run.reports - 1);
}

TEST(SerialPenSource, TabletStatsMidStreamLoseNoReport) {
  const std::string path = socket_path("stats");
  test::FakeSerialTablet tablet(path, kShort);
  auto source = SerialPenSource::open({.path = path});
  ASSERT_TRUE(source) << source.error().message;
  std::size_t before = 0;
  while (before < 50)
    if ((*source)->read(1000).status == ReadResult::Kind::report) ++before;
  auto stats = (*source)->tablet_stats();
  ASSERT_TRUE(stats) << stats.error().message;
  const Readout rest = read_all(**source);
  EXPECT_EQ(before + rest.reports, tablet.reports_sent());
}

TEST(SerialPenSource, ALinkThatClosesIsOpenedAgainWhenTheTabletIsBack) {
  const std::string path = socket_path("replug");
  auto first = std::make_unique<test::FakeSerialTablet>(path, kShort);
  auto source = SerialPenSource::open({.path = path, .reopen_poll_ms = 20});
  ASSERT_TRUE(source) << source.error().message;
  EXPECT_TRUE(read_all(**source).lost);
  first.reset();
  EXPECT_EQ((*source)->read(50).status, ReadResult::Kind::timeout);  // nobody there yet
  test::FakeSerialTablet second(path, kShort);
  ReadResult r;
  for (int i = 0; i < 100 && r.status != ReadResult::Kind::device_added; ++i) r = (*source)->read(50);
  ASSERT_EQ(r.status, ReadResult::Kind::device_added);
  EXPECT_EQ(r.message, path);
  expect_script(read_all(**source), 1000);
}

// A USB tablet replugged comes back as another ttyACM, while another tablet took its old one: it
// is found where its by-id link (or its serial number) now leads, and the other is left alone.
TEST(SerialPenSource, AReplugOnAnotherTtyIsFollowedByTheTabletsSerialNumber) {
  test::FakeTtyTree tree("replug");
  tree.plug("ttyACM0", "1-2", "AAA");
  auto first = std::make_unique<test::FakeSerialTablet>(tree.node("ttyACM0"), kShort);
  auto source = SerialPenSource::open({.path = tree.node("ttyACM0"), .reopen_poll_ms = 20, .tty_roots = tree.roots()});
  ASSERT_TRUE(source) << source.error().message;
  EXPECT_TRUE(read_all(**source).lost);
  first.reset();
  tree.unplug("ttyACM0", "AAA");
  tree.plug("ttyACM0", "1-3", "BBB");
  test::FakeSerialTablet other(tree.node("ttyACM0"), kShort);
  for (int i = 0; i < 5; ++i) EXPECT_EQ((*source)->read(30).status, ReadResult::Kind::timeout);  // not ours
  tree.plug("ttyACM1", "1-2", "AAA", /*with_by_id=*/false);
  test::FakeSerialTablet ours(tree.node("ttyACM1"), kShort);
  ReadResult r;
  for (int i = 0; i < 100 && r.status != ReadResult::Kind::device_added; ++i) r = (*source)->read(50);
  ASSERT_EQ(r.status, ReadResult::Kind::device_added);
  EXPECT_EQ(r.message, tree.node("ttyACM1") + " (was " + tree.node("ttyACM0") + ")");
  EXPECT_EQ((*source)->devices().front().path, tree.node("ttyACM1"));
  expect_script(read_all(**source), 1000);
}

TEST(SerialPenSource, ASilentTabletIsAClearError) {
  const std::string path = socket_path("silent");
  test::FakeSerialTablet tablet(path, kShort, {.silent = true});
  auto source = SerialPenSource::open({.path = path, .request_timeout_ms = 30, .request_attempts = 3});
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().message, path +
                                        ": no answer to get_identity after 3 attempts: is the tablet's "
                                        "firmware running, at 1000000 baud?");
}

TEST(SerialPenSource, AMissingOrWrongPathIsAClearError) {
  auto missing = SerialPenSource::open({.path = "/nonexistent/ttyACM9"});
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, "/nonexistent/ttyACM9: No such file or directory");
  auto not_serial = SerialPenSource::open({.path = "/dev/null"});
  ASSERT_FALSE(not_serial);
  EXPECT_EQ(not_serial.error().message, "/dev/null: not a serial device or socket");
}

}  // namespace
}  // namespace inkshape::host
