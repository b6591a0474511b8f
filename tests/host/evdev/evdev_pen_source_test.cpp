#include "inkshape/host/evdev/evdev_pen_source.h"

#include <chrono>
#include <deque>
#include <linux/input-event-codes.h>
#include <map>

#include <gtest/gtest.h>

#include "inkshape/host/evdev/evdev_reports.h"
#include "inkshape/host/pen/multi_pen_source.h"
#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/pen/tablet_nodes.h"

#include "fake_sysfs.h"

namespace inkshape::host {
namespace {

EvdevDevice intuos(const std::string& path) {
  EvdevDevice d;
  d.name = "Wacom Intuos Pro M Pen";
  d.path = path;
  d.vendor_id = 0x056a;
  d.product_id = 0x0374;
  d.x = EvdevAxis{0, 44800, 200, 0};
  d.y = EvdevAxis{0, 29600, 200, 0};
  d.pressure = EvdevAxis{0, 8191, 0, 0};
  d.keys = {BTN_TOOL_PEN, BTN_TOOL_RUBBER, BTN_TOUCH, BTN_STYLUS, BTN_STYLUS2};
  return d;
}

std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// A node made of data: each read() hands over the next batch of events, then says `gone`
/// once the batches run out if it was told to be unplugged.
class FakeNode final : public EvdevNode {
 public:
  FakeNode(EvdevDevice d, std::deque<std::vector<EvdevEvent>> batches, bool unplug)
      : device_(std::move(d)), batches_(std::move(batches)), unplug_(unplug) {}
  const EvdevDevice& device() const override { return device_; }
  Status read(int, std::vector<EvdevEvent>& out) override {
    if (batches_.empty()) return unplug_ ? Status::gone : Status::timeout;
    for (EvdevEvent e : batches_.front()) {
      e.time_us = now_us();
      out.push_back(e);
    }
    batches_.pop_front();
    return Status::events;
  }

 private:
  EvdevDevice device_;
  std::deque<std::vector<EvdevEvent>> batches_;
  bool unplug_;
};

std::vector<EvdevEvent> pen_frame(int x, int y, int pressure) {
  return {{0, EV_ABS, ABS_X, x, 0},
          {0, EV_ABS, ABS_Y, y, 0},
          {0, EV_ABS, ABS_PRESSURE, pressure, 0},
          {0, EV_SYN, SYN_REPORT, 0, 0}};
}

std::vector<EvdevEvent> with_key(int code, int value, std::vector<EvdevEvent> frame) {
  frame.insert(frame.begin(), {0, EV_KEY, static_cast<std::uint16_t>(code), value, 0});
  return frame;
}

/// Reads until `n` reports or `tries` reads; collects what else happened.
struct Reads {
  std::vector<RawReport> reports;
  std::vector<ReadResult::Kind> changes;
};
Reads read_reports(PenSource& s, std::size_t n, int tries = 50) {
  Reads out;
  for (int i = 0; i < tries && out.reports.size() < n; ++i) {
    ReadResult r = s.read(10);
    if (r.status == ReadResult::Kind::report)
      out.reports.push_back(r.report);
    else if (r.status != ReadResult::Kind::timeout)
      out.changes.push_back(r.status);
  }
  return out;
}

TEST(EvdevPenSource, FramesArriveAsReportsOfTheSynthesizedDescriptor) {
  std::deque<std::vector<EvdevEvent>> batches = {with_key(BTN_TOOL_PEN, 1, pen_frame(100, 200, 0)),
                                                 pen_frame(110, 210, 3000), pen_frame(120, 220, 3100)};
  EvdevOpenOptions o;
  o.path = "/dev/input/event5";
  o.opener = [&](const std::string& path, bool) -> Expected<std::unique_ptr<EvdevNode>> {
    return std::unique_ptr<EvdevNode>(std::make_unique<FakeNode>(intuos(path), batches, false));
  };
  auto src = EvdevPenSource::open(o);
  ASSERT_TRUE(src) << src.error().message;
  ASSERT_EQ((*src)->devices().size(), 1u);
  EXPECT_EQ((*src)->devices()[0].path, "/dev/input/event5");
  EXPECT_EQ((*src)->devices()[0].report_descriptor, evdev_report_descriptor(intuos("")));
  const Reads got = read_reports(**src, 3);
  ASSERT_EQ(got.reports.size(), 3u);
  EvdevPenFrame f;
  f.in_range = true;
  f.x = 120;
  f.y = 220;
  f.pressure = 3100;
  EXPECT_EQ(got.reports[2].bytes, evdev_report(intuos(""), f));
  EXPECT_LE(got.reports[0].t, got.reports[2].t);
  EXPECT_GE(got.reports[0].t, 0.0);
  // The whole host path reads them: a pipeline built from the source's device decodes the pen.
  auto pipeline = PenPipeline::create((*src)->devices()[0], {}, {});
  ASSERT_TRUE(pipeline) << pipeline.error().message;
  std::vector<StrokeEvent> events;
  for (const RawReport& r : got.reports) ASSERT_TRUE(pipeline->feed(r.bytes, r.t, events));
  EXPECT_EQ(pipeline->stats().pen_reports, 3u);
}

// The tablet is grabbed while inkshape reads it (the desktop's cursor stays still), unless the
// user asks otherwise (--no-grab, kiosk key grab = no); a replugged tablet is grabbed again.
TEST(EvdevPenSource, TheNodeIsGrabbedUnlessToldNot) {
  for (const bool grab : {true, false}) {
    std::vector<bool> asked;
    std::deque<std::vector<EvdevEvent>> batches = {with_key(BTN_TOOL_PEN, 1, pen_frame(100, 200, 0))};
    EvdevOpenOptions o;
    o.path = "/dev/input/event5";
    o.grab = grab;
    o.opener = [&](const std::string& path, bool g) -> Expected<std::unique_ptr<EvdevNode>> {
      asked.push_back(g);
      return std::unique_ptr<EvdevNode>(std::make_unique<FakeNode>(intuos(path), batches, false));
    };
    auto src = EvdevPenSource::open(o);
    ASSERT_TRUE(src) << src.error().message;
    EXPECT_EQ(asked, std::vector<bool>{grab});
  }
  EXPECT_TRUE(EvdevOpenOptions{}.grab);  // the default
}

TEST(EvdevPenSource, AnOpenErrorIsTheOpeners) {
  EvdevOpenOptions o;
  o.path = "/dev/input/event9";
  o.opener = [](const std::string& path, bool) -> Expected<std::unique_ptr<EvdevNode>> {
    return make_error("cannot open " + path + ": user nobody lacks read permission");
  };
  auto src = EvdevPenSource::open(o);
  ASSERT_FALSE(src);
  EXPECT_EQ(src.error().message, "cannot open /dev/input/event9: user nobody lacks read permission");
}

// Replugged, the tablet comes back at another event number; the source finds it by name and
// VID:PID in sysfs and reads on, with the pen state of the new node.
TEST(EvdevPenSource, AnUnpluggedTabletIsFoundAgainWhenReplugged) {
  test::FakeSysfs sys;
  sys.add("event5", "Wacom Intuos Pro M Pen", test::kPenKeys, test::kPenAbs);
  std::map<std::string, int> opened;
  EvdevOpenOptions o;
  o.path = "/dev/input/event5";
  o.reopen_poll_ms = 5;
  o.scan = sys.options();
  o.opener = [&](const std::string& path, bool) -> Expected<std::unique_ptr<EvdevNode>> {
    ++opened[path];
    const bool first = path == "/dev/input/event5";
    std::deque<std::vector<EvdevEvent>> batches = {with_key(BTN_TOOL_PEN, 1, pen_frame(first ? 1 : 2, 0, 0))};
    return std::unique_ptr<EvdevNode>(std::make_unique<FakeNode>(intuos(path), batches, first));
  };
  auto src = EvdevPenSource::open(o);
  ASSERT_TRUE(src);
  const Reads before = read_reports(**src, 1);
  ASSERT_EQ(before.reports.size(), 1u);
  // Unplugged: one device_lost, then nothing while sysfs has no such tablet.
  sys.remove("event5");
  sys.add("event6", "Wacom Intuos Pro M Finger", "2000 0 0 0 0 0", "3");
  const Reads away = read_reports(**src, 1, 10);
  EXPECT_TRUE(away.reports.empty());
  ASSERT_EQ(away.changes.size(), 1u);
  EXPECT_EQ(away.changes[0], ReadResult::Kind::device_lost);
  // Back as event7.
  sys.add("event7", "Wacom Intuos Pro M Pen", test::kPenKeys, test::kPenAbs);
  const Reads back = read_reports(**src, 1);
  ASSERT_EQ(back.changes.size(), 1u);
  EXPECT_EQ(back.changes[0], ReadResult::Kind::device_added);
  ASSERT_EQ(back.reports.size(), 1u);
  EXPECT_EQ((*src)->devices()[0].path, "/dev/input/event7");
  EXPECT_EQ(opened["/dev/input/event7"], 1);
  EvdevPenFrame f;
  f.in_range = true;
  f.x = 2;
  EXPECT_EQ(back.reports[0].bytes, evdev_report(intuos(""), f));
}

// Hot-plug as the daemon composes it: every evdev pen sysfs lists, read by a MultiPenSource that
// rescans; a tablet plugged in later is announced and read.
TEST(EvdevPenSource, ATabletPluggedInLaterIsPickedUpByTheDaemonsSource) {
  test::FakeSysfs sys;
  sys.add("event5", "Wacom Intuos Pro M Pen", test::kPenKeys, test::kPenAbs);
  EvdevOpener opener = [](const std::string& path, bool) -> Expected<std::unique_ptr<EvdevNode>> {
    const int x = path == "/dev/input/event5" ? 5 : 9;
    std::deque<std::vector<EvdevEvent>> batches = {with_key(BTN_TOOL_PEN, 1, pen_frame(x, 0, 0))};
    return std::unique_ptr<EvdevNode>(std::make_unique<FakeNode>(intuos(path), batches, false));
  };
  PenBackend backend;
  backend.enumerate = [&] {
    std::vector<TabletNode> nodes;
    for (const EvdevDevice& d : enumerate_evdev_pens(sys.options()))
      nodes.push_back({d.path, d.name, d.vendor_id, d.product_id, -1, true});
    return choose_tablet_nodes({}, nodes);
  };
  backend.open = [&](const std::string& path) -> Expected<std::unique_ptr<PenSource>> {
    EvdevOpenOptions o;
    o.path = path;
    o.scan = sys.options();
    o.opener = opener;
    auto src = EvdevPenSource::open(o);
    if (!src) return src.error();
    return std::unique_ptr<PenSource>(std::move(*src));
  };
  MultiPenSource multi(backend, 10);
  auto read_one = [&](std::size_t& added) {
    for (int i = 0; i < 200; ++i) {
      const ReadResult r = multi.read(10);
      if (r.status == ReadResult::Kind::device_added) ++added;
      if (r.status == ReadResult::Kind::report) return r.report;
    }
    return RawReport{};
  };
  std::size_t added = 0;
  const RawReport first = read_one(added);
  ASSERT_FALSE(first.bytes.empty());
  // A second tablet of another model arrives.
  sys.add("event9", "Wacom Cintiq Pro 16 Pen", test::kPenKeys, test::kPenAbs, "2", "056a", "0350");
  const RawReport second = read_one(added);
  ASSERT_FALSE(second.bytes.empty());
  EXPECT_NE(first.device, second.device);
  EXPECT_EQ(added, 2u);
  ASSERT_EQ(multi.devices().size(), 2u);
  EXPECT_EQ(multi.devices()[second.device].path, "/dev/input/event9");
}

}  // namespace
}  // namespace inkshape::host
