// The firmware image booted under qemu-system-arm, read by the host through SerialPenSource and
// the same pipeline a USB tablet goes through: the strokes that come out are the script's.

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "inkshape/device_proto/pen_script.h"
#include "inkshape/device_proto/report_descriptor.h"
#include "inkshape/host/daemon/daemon.h"
#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/host/serial/serial_pen_source.h"
#include "inkshape/util/text_file.h"

#include "link_proxy.h"
#include "qemu_tablet.h"
#include "scripted_strokes.h"

namespace inkshape {
namespace {

constexpr std::uint32_t kPeriodUs = 1000;  // the host sets 1 kHz

struct Decoded {
  std::vector<std::vector<std::uint8_t>> reports;
  std::vector<host::StrokeEvent> events;
  std::vector<core::Stroke> strokes;
  bool lost = false;
};

host::PenPipeline pipeline_for(const host::DeviceInfo& device) {
  host::NormalizerConfig config;
  config.canvas = {test::kScriptCanvasWidth, test::kScriptCanvasHeight};
  auto p = host::PenPipeline::create(device, {}, config);
  EXPECT_TRUE(p) << (p ? "" : p.error().message);
  return std::move(*p);
}

void feed(host::PenPipeline& pipeline, const std::vector<std::uint8_t>& report, Decoded& out) {
  const std::size_t before = out.events.size();
  (void)pipeline.feed(report, 0, out.events);
  for (std::size_t i = before; i < out.events.size(); ++i)
    if (out.events[i].type == host::StrokeEvent::Type::ended) out.strokes.push_back(out.events[i].stroke);
}

/// Reads the tablet until its link closes (the board powers off at the script's end).
Decoded read_until_closed(host::SerialPenSource& source) {
  Decoded d;
  host::PenPipeline pipeline = pipeline_for(source.devices().front());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!d.lost && std::chrono::steady_clock::now() < deadline) {
    const host::ReadResult r = source.read(500);
    if (r.status == host::ReadResult::Kind::device_lost) d.lost = true;
    if (r.status != host::ReadResult::Kind::report) continue;
    d.reports.push_back(r.report.bytes);
    feed(pipeline, r.report.bytes, d);
  }
  return d;
}

void expect_the_script(const Decoded& d) {
  const auto want = test::scripted_strokes(device_proto::demo_script(), kPeriodUs);
  ASSERT_EQ(d.strokes.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    test::expect_stroke_is_scripted(d.strokes[i], want[i], "stroke " + std::to_string(i));
  EXPECT_EQ(test::event_names(d.events), test::scripted_events(device_proto::demo_script(), kPeriodUs));
}

std::string temp_socket(const char* name) {
  return "/tmp/inkshape-qemu-" + std::to_string(::getpid()) + "-" + name + ".sock";
}

TEST(Mps2An386Firmware, BootsUnderQemuAndDrawsItsScriptThroughTheHostPipeline) {
  if (auto why = test::qemu_tablet_unavailable(INKSHAPE_FIRMWARE_ELF)) GTEST_SKIP() << *why;
  test::QemuTablet qemu(INKSHAPE_FIRMWARE_ELF, "pty");
  ASSERT_TRUE(qemu.started());
  const std::string pty = qemu.wait_for_pty();
  ASSERT_FALSE(pty.empty()) << qemu.output();
  auto source = host::SerialPenSource::open({.path = pty, .report_rate_hz = 1000});
  ASSERT_TRUE(source) << source.error().message << "\n" << qemu.output();
  EXPECT_EQ((*source)->devices().front().name, device_proto::kProductName);

  const Decoded d = read_until_closed(**source);
  EXPECT_TRUE(d.lost);
  EXPECT_EQ(qemu.wait(10000), 0) << qemu.output();  // powered off at the script's end
  expect_the_script(d);
  const host::SerialLinkCounters c = (*source)->counters();
  EXPECT_EQ(c.frames.crc_errors + c.frames.bad_lengths, 0u);
}

// inkshape-replay records the emulated tablet into an ordinary hid-recorder trace, which then
// replays into the script's strokes like any other trace.
TEST(Mps2An386Firmware, RecordsIntoATraceThatReplaysToTheScript) {
  if (auto why = test::qemu_tablet_unavailable(INKSHAPE_FIRMWARE_ELF)) GTEST_SKIP() << *why;
  test::QemuTablet qemu(INKSHAPE_FIRMWARE_ELF, "pty");
  const std::string pty = qemu.wait_for_pty();
  ASSERT_FALSE(pty.empty()) << qemu.output();
  const std::string trace = "/tmp/inkshape-qemu-" + std::to_string(::getpid()) + ".hid";
  const std::string cmd =
      std::string(INKSHAPE_REPLAY) + " record --serial " + pty + " --serial-rate 1000 -o " + trace + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(qemu.wait(10000), 0) << qemu.output();
  auto text = util::read_text_file(trace);
  ASSERT_TRUE(text) << text.error().message;
  auto rec = host::parse_trace(*text);
  ASSERT_TRUE(rec) << rec.error().message;
  ASSERT_EQ(rec->devices.size(), 1u);
  EXPECT_EQ(rec->devices[0].name, device_proto::kProductName);
  host::DeviceInfo device;
  device.report_descriptor = rec->devices[0].descriptor;
  host::PenPipeline pipeline = pipeline_for(device);
  Decoded d;
  for (const auto& e : rec->events) feed(pipeline, e.bytes, d);
  expect_the_script(d);
  std::remove(trace.c_str());
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The daemon on the emulated tablet, as `inkshaped --serial` runs it: of the script's strokes the
// closed square loop makes a blob; the open arcs are refused and the eraser finds nothing to
// erase, and the daemon goes on.
TEST(Mps2An386Firmware, DrivesTheDaemonToABlob) {
  if (auto why = test::qemu_tablet_unavailable(INKSHAPE_FIRMWARE_ELF)) GTEST_SKIP() << *why;
  const auto dir = std::filesystem::temp_directory_path() / ("inkshape-qemu-daemon-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  test::QemuTablet qemu(INKSHAPE_FIRMWARE_ELF, "pty");
  auto source = host::SerialPenSource::open({.path = qemu.wait_for_pty(), .report_rate_hz = 1000});
  ASSERT_TRUE(source) << source.error().message;
  host::DaemonOptions o;
  o.socket = (dir / "s.sock").string();
  o.export_dir = (dir / "export").string();
  std::vector<std::string> log;
  std::mutex log_mutex;
  {
    host::Daemon daemon(o, [&](host::LogLevel, const std::string& m) {
      std::lock_guard lock(log_mutex);
      log.push_back(m);
    });
    ASSERT_TRUE(daemon.start(std::move(*source)));
    EXPECT_EQ(qemu.wait(20000), 0) << qemu.output();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline &&
           count_of(read_file(dir / "export" / "session.json"), "\"op\": \"stroke\"") == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const std::string session = read_file(dir / "export" / "session.json");
  EXPECT_EQ(count_of(session, "\"op\": \"stroke\""), 1u) << session;
  EXPECT_GT(std::filesystem::file_size(dir / "export" / "scene.obj"), 1000u);
  std::lock_guard lock(log_mutex);
  std::string all;
  for (const std::string& m : log) all += m + "\n";
  EXPECT_NE(all.find("stroke is open"), std::string::npos) << all;
  std::filesystem::remove_all(dir);
}

/// The strokes of `reports` with the reports each one spans.
struct Spanned {
  core::Stroke stroke;
  std::size_t first = 0, last = 0;
};

std::vector<Spanned> strokes_with_spans(const host::DeviceInfo& device, const std::vector<test::ForwardedReport>& rs) {
  host::PenPipeline pipeline = pipeline_for(device);
  std::vector<Spanned> out;
  Decoded d;
  std::size_t began = 0;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const std::size_t before = d.events.size();
    feed(pipeline, rs[i].bytes, d);
    for (std::size_t e = before; e < d.events.size(); ++e) {
      if (d.events[e].type == host::StrokeEvent::Type::began) began = i;
      if (d.events[e].type == host::StrokeEvent::Type::ended) out.push_back({d.events[e].stroke, began, i});
    }
  }
  return out;
}

bool same_points(const core::Stroke& a, const core::Stroke& b) {
  if (a.tool != b.tool || a.points.size() != b.points.size()) return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].x != b.points[i].x || a.points[i].y != b.points[i].y ||
        a.points[i].pressure != b.points[i].pressure)
      return false;
  return true;
}

TEST(Mps2An386Firmware, ADamagedLinkRecoversWithinOneFrameAndLosesNoIntactStroke) {
  if (auto why = test::qemu_tablet_unavailable(INKSHAPE_FIRMWARE_ELF)) GTEST_SKIP() << *why;
  const std::string qemu_socket = temp_socket("chardev"), host_socket = temp_socket("host");
  ::unlink(qemu_socket.c_str());
  test::QemuTablet qemu(INKSHAPE_FIRMWARE_ELF, "unix:" + qemu_socket + ",server=on,wait=on");
  test::LinkProxy proxy(qemu_socket, host_socket, {});
  auto source = host::SerialPenSource::open({.path = host_socket, .report_rate_hz = 1000});
  ASSERT_TRUE(source) << source.error().message << "\n" << qemu.output();
  EXPECT_GE((*source)->counters().retries, 1u);  // its first request was lost on the way

  const Decoded d = read_until_closed(**source);
  EXPECT_EQ(qemu.wait(10000), 0) << qemu.output();
  const std::vector<test::ForwardedReport>& sent = proxy.finish();

  // Every report that arrived intact was decoded, in order, and nothing else was.
  std::vector<std::vector<std::uint8_t>> intact;
  for (const auto& r : sent)
    if (r.intact) intact.push_back(r.bytes);
  ASSERT_LT(intact.size(), sent.size());
  std::size_t same = 0;
  while (same < d.reports.size() && same < intact.size() && d.reports[same] == intact[same]) ++same;
  EXPECT_EQ(same, intact.size()) << "the first difference is at intact report " << same << " of " << intact.size()
                                 << "; " << d.reports.size() << " decoded, " << sent.size() << " sent";
  EXPECT_EQ(d.reports.size(), intact.size());
  const host::SerialLinkCounters c = (*source)->counters();
  EXPECT_GT(c.frames.crc_errors + c.frames.bad_lengths, 0u);

  // A stroke none of whose reports was damaged is there whole, and it is the script's.
  const auto want = test::scripted_strokes(device_proto::demo_script(), kPeriodUs);
  const auto all = strokes_with_spans((*source)->devices().front(), sent);
  ASSERT_EQ(all.size(), want.size());
  std::size_t whole = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    bool damaged = false;
    for (std::size_t k = all[i].first; k <= all[i].last; ++k) damaged = damaged || !sent[k].intact;
    if (damaged) continue;
    ++whole;
    test::expect_stroke_is_scripted(all[i].stroke, want[i], "stroke " + std::to_string(i));
    bool found = false;
    for (const core::Stroke& s : d.strokes) found = found || same_points(s, all[i].stroke);
    EXPECT_TRUE(found) << "intact stroke " << i << " was lost";
  }
  EXPECT_GE(whole, 1u);
  EXPECT_LT(whole, all.size());  // the damage reached some strokes, so the test tests something
}

}  // namespace
}  // namespace inkshape
