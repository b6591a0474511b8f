// Live-path latencies of the daemon, in-process (host::Daemon) with a real socket client:
//  - pen-up -> mesh frame received, for one 400 px blob stroke (median over the iterations);
//  - ink latency: a pen report handed to the daemon -> its ink frame received by the viewer.
// The edits (contour overlay, handle drags, curves) are in daemon_edit_bench.cpp, the shared
// pieces in daemon_bench_support.h. The pen is the device-proto firmware model (inkshape-replay
// synth) played at its real 200 Hz, except for the serial tablet: the firmware image booted under
// qemu-system-arm at 1 kHz, read through SerialPenSource: a report arriving from the emulated board
// -> its ink frame received.
#include <benchmark/benchmark.h>

#include "daemon_bench_support.h"
#include "qemu_tablet.h"

namespace {

using namespace inkshape;
using namespace inkshape::daemon_bench;

void BM_PenUpToMeshFrame(benchmark::State& state) {
  core::Sketch sk;
  core::Stroke s;
  for (int i = 0; i <= 120; ++i)  // a 400 px circle
    s.points.push_back({512 + 200 * std::cos(2 * M_PI * i / 120), 384 + 200 * std::sin(2 * M_PI * i / 120)});
  sk.strokes.push_back(s);
  const host::Recording rec = replay::synthesize_trace(sk, {});
  const auto [dev, reports] = played(rec);

  const std::string sock =
      (std::filesystem::temp_directory_path() / ("inkshape_bench_" + std::to_string(::getpid()) + ".sock")).string();
  auto source = std::make_unique<QueueSource>(dev);
  QueueSource* src = source.get();
  host::DaemonOptions o;
  o.socket = sock;
  host::Daemon daemon(o, [](host::LogLevel l, const std::string& m) {
    if (std::getenv("INKSHAPE_BENCH_LOG") && l <= host::LogLevel::info) std::fprintf(stderr, "%s\n", m.c_str());
  });
  if (!daemon.start(std::move(source))) {
    state.SkipWithError("daemon did not start");
    return;
  }
  const int fd = connect_to(sock);
  protocol::FrameReader reader;
  std::vector<double> ink_ms;
  std::vector<double> mesh_ms;
  std::uint32_t parts_seen = 0;
  auto receive_until_new_mesh = [&]() -> double {
    Clock::time_point pen_up{};
    while (true) {
      std::uint8_t buf[1 << 16];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) return -1;
      const Clock::time_point now = Clock::now();
      reader.feed(std::span(buf, static_cast<std::size_t>(n)));
      while (true) {
        auto f = reader.next();
        if (!f || !f->has_value()) break;
        if (auto* ink = std::get_if<protocol::Ink>(&**f)) {
          const Clock::time_point handed = src->last_before(now);
          if (ink->state == protocol::Ink::State::drawing)
            ink_ms.push_back(std::chrono::duration<double, std::milli>(now - handed).count());
          else
            pen_up = handed;  // the lift-off report
        } else if (auto* m = std::get_if<protocol::MeshFrame>(&**f)) {
          if (m->part > parts_seen && pen_up != Clock::time_point{}) {
            parts_seen = m->part;
            return std::chrono::duration<double>(now - pen_up).count();
          }
        }
      }
    }
  };
  for (auto _ : state) {
    src->push(reports);
    const double s_up = receive_until_new_mesh();
    if (s_up < 0) {
      state.SkipWithError("connection lost");
      break;
    }
    mesh_ms.push_back(1e3 * s_up);
    state.SetIterationTime(s_up);
    // Arg 0: every stroke on an empty scene; 1: the strokes pile up, each attached to the last.
    if (state.range(0) == 0) {
      if (!undo_and_wait_for_removal(fd, reader)) break;
      parts_seen = 0;
    }
  }
  ::close(fd);
  state.counters["pen_up_to_mesh_median_ms"] = median_of(mesh_ms);
  state.counters["pen_up_to_mesh_last_ms"] = mesh_ms.empty() ? 0.0 : mesh_ms.back();
  // The last ten parts of a pile (41-50 of 50): the top of the pile, steadier than one sample.
  const std::size_t top = mesh_ms.size() > 10 ? mesh_ms.size() - 10 : 0;
  state.counters["pen_up_to_mesh_top10_median_ms"] = median_of({mesh_ms.begin() + static_cast<std::ptrdiff_t>(top), mesh_ms.end()});
  state.counters["ink_latency_median_ms"] = median_of(ink_ms);
  state.counters["ink_latency_p99_ms"] = p99_of(ink_ms);
  state.counters["ink_frames"] = static_cast<double>(ink_ms.size());
}
BENCHMARK(BM_PenUpToMeshFrame)->Arg(0)->Arg(1)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);
// The pile: the 50th part's latency is `last`.
BENCHMARK(BM_PenUpToMeshFrame)->Arg(1)->UseManualTime()->Iterations(50)->Unit(benchmark::kMillisecond);

// A source whose reports are timestamped as they are handed to the daemon.
class StampedSource final : public host::PenSource {
 public:
  explicit StampedSource(std::unique_ptr<host::PenSource> inner) : inner_(std::move(inner)) {}
  const std::vector<host::DeviceInfo>& devices() const override { return inner_->devices(); }
  host::ReadResult read(int timeout_ms) override {
    host::ReadResult r = inner_->read(timeout_ms);
    if (r.status == host::ReadResult::Kind::report) handed_.stamp();
    return r;
  }
  Clock::time_point last_before(Clock::time_point t) { return handed_.last_before(t); }
  std::size_t handed() { return handed_.count(); }

 private:
  std::unique_ptr<host::PenSource> inner_;
  HandOuts handed_;
};

/// The emulated tablet's whole script through the daemon: each ink frame's latency behind the
/// latest report the serial link delivered before it.
void BM_SerialReportToInkFrame(benchmark::State& state) {
  if (auto why = test::qemu_tablet_unavailable(INKSHAPE_FIRMWARE_ELF)) {
    state.SkipWithError(why->c_str());
    return;
  }
  std::vector<double> ink_ms;
  std::size_t reports = 0;
  for (auto _ : state) {
    test::QemuTablet qemu(INKSHAPE_FIRMWARE_ELF, "pty");
    auto serial = host::SerialPenSource::open({.path = qemu.wait_for_pty(), .report_rate_hz = 1000});
    if (!serial) {
      state.SkipWithError(serial.error().message.c_str());
      return;
    }
    auto source = std::make_unique<StampedSource>(std::move(*serial));
    StampedSource* src = source.get();
    const std::string sock =
        (std::filesystem::temp_directory_path() / ("inkshape_bench_serial_" + std::to_string(::getpid()) + ".sock"))
            .string();
    host::DaemonOptions o;
    o.socket = sock;
    host::Daemon daemon(o, [](host::LogLevel, const std::string&) {});
    if (!daemon.start(std::move(source))) {
      state.SkipWithError("daemon did not start");
      return;
    }
    const int fd = connect_to(sock);
    protocol::FrameReader reader;
    const Clock::time_point end = Clock::now() + std::chrono::seconds(8);
    while (Clock::now() < end && qemu.wait(0) < 0) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      std::uint8_t buf[1 << 16];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      const Clock::time_point now = Clock::now();
      reader.feed(std::span(buf, static_cast<std::size_t>(n)));
      while (auto f = reader.next()) {
        if (!f->has_value()) break;
        if (auto* ink = std::get_if<protocol::Ink>(&**f); ink && ink->state == protocol::Ink::State::drawing)
          ink_ms.push_back(std::chrono::duration<double, std::milli>(now - src->last_before(now)).count());
      }
    }
    reports = src->handed();
    ::close(fd);
  }
  state.counters["reports"] = static_cast<double>(reports);
  state.counters["ink_frames"] = static_cast<double>(ink_ms.size());
  state.counters["report_to_ink_median_ms"] = median_of(ink_ms);
  state.counters["report_to_ink_p99_ms"] = p99_of(ink_ms);
}
BENCHMARK(BM_SerialReportToInkFrame)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

