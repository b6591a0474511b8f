// Live-path latencies of the daemon, in-process (host::Daemon) with a real socket client:
//  - pen-up -> mesh frame received, for one 400 px blob stroke (median over the iterations);
//  - ink latency: a pen report handed to the daemon -> its ink frame received by the viewer;
//  - contour mode: pen-up of the bean -> the overlay of its hidden contours received;
//  - curves mode: pen-up of a 200-point backbone, or of its redraw from a turned view -> the overlay
//    with the new curve received (seed ch. 5);
//  - a hidden control point's drag (seed §3.8): one position sent -> the new surface received, and
//    a burst of positions at the pen's rate -> the surface of the last one received (coalescing).
// The pen is the device-proto firmware model (inkshape-replay synth) played at its real 200 Hz,
// except for
//  - the serial tablet: the firmware image booted under qemu-system-arm at 1 kHz, read through
//    SerialPenSource: a report arriving from the emulated board -> its ink frame received.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <poll.h>
#include <sstream>
#include <sys/socket.h>
#include <sys/un.h>
#include <thread>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/control_points.h"
#include "inkshape/core/io/sketch_json.h"
#include "inkshape/host/daemon/daemon.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/host/serial/serial_pen_source.h"
#include "inkshape/protocol/protocol.h"
#include "inkshape/replay/synth.h"

#include "qemu_tablet.h"

namespace {

using namespace inkshape;
using Clock = std::chrono::steady_clock;

// When a source handed its reports to the daemon, for the latencies measured from them.
class HandOuts {
 public:
  void stamp() {
    std::lock_guard l(m_);
    times_.push_back(Clock::now());
  }
  // The latest hand-out at or before `t`.
  Clock::time_point last_before(Clock::time_point t) {
    std::lock_guard l(m_);
    auto it = std::upper_bound(times_.begin(), times_.end(), t);
    return it == times_.begin() ? t : *(it - 1);
  }
  std::size_t count() {
    std::lock_guard l(m_);
    return times_.size();
  }

 private:
  std::mutex m_;
  std::vector<Clock::time_point> times_;
};

// Reports pushed by the benchmark, handed out at their due times; each hand-out is timestamped.
class QueueSource final : public host::PenSource {
 public:
  explicit QueueSource(host::DeviceInfo d) { devices_.push_back(std::move(d)); }
  const std::vector<host::DeviceInfo>& devices() const override { return devices_; }
  void push(std::vector<std::pair<double, std::vector<std::uint8_t>>> reports) {
    std::lock_guard lock(m_);
    const Clock::time_point base = Clock::now();
    for (auto& [t, b] : reports)
      q_.push_back(
          {base + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t)), std::move(b)});
    cv_.notify_one();
  }
  host::ReadResult read(int timeout_ms) override {
    std::unique_lock lock(m_);
    host::ReadResult r;
    if (!cv_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] { return !q_.empty(); })) return r;
    auto [due, bytes] = std::move(q_.front());
    q_.pop_front();
    lock.unlock();
    std::this_thread::sleep_until(due);
    r.status = host::ReadResult::Kind::report;
    r.report.bytes = std::move(bytes);
    r.report.t = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
    handed_.stamp();
    return r;
  }
  Clock::time_point last_before(Clock::time_point t) { return handed_.last_before(t); }

 private:
  std::vector<host::DeviceInfo> devices_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<std::pair<Clock::time_point, std::vector<std::uint8_t>>> q_;
  HandOuts handed_;
};

int connect_to(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof(a.sun_path) - 1);
  for (int i = 0; i < 100 && ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return fd;
}

/// A recording as the benchmark plays it: its pen, and its reports timed from the first.
std::pair<host::DeviceInfo, std::vector<std::pair<double, std::vector<std::uint8_t>>>> played(
    const host::Recording& rec) {
  std::vector<std::pair<double, std::vector<std::uint8_t>>> reports;
  for (const auto& e : rec.events)
    reports.emplace_back(static_cast<double>(e.time_us - rec.events[0].time_us) / 1e6, e.bytes);
  return {host::recorded_device_info(rec, 0), std::move(reports)};
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double p99_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, v.size() * 99 / 100)];
}

/// Undoes the last operation from the viewer's socket and waits until the daemon removes its part.
bool undo_and_wait_for_removal(int fd, protocol::FrameReader& reader) {
  const std::vector<std::uint8_t> undo = protocol::encode(protocol::Command{protocol::Command::Kind::undo, ""});
  if (::send(fd, undo.data(), undo.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(undo.size())) return false;
  for (;;) {
    std::uint8_t buf[1 << 16];
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return false;
    reader.feed(std::span(buf, static_cast<std::size_t>(n)));
    while (auto f = reader.next()) {
      if (!f->has_value()) break;
      if (std::holds_alternative<protocol::Remove>(**f)) return true;
    }
  }
}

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
  state.counters["ink_latency_median_ms"] = median_of(ink_ms);
  state.counters["ink_latency_p99_ms"] = p99_of(ink_ms);
  state.counters["ink_frames"] = static_cast<double>(ink_ms.size());
}
BENCHMARK(BM_PenUpToMeshFrame)->Arg(0)->Arg(1)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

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

core::Sketch bundled_sketch(const std::string& name) {
  std::ifstream in(std::string(INKSHAPE_SKETCHES) + "/" + name + ".json");
  std::stringstream text;
  text << in.rdbuf();
  return core::parse_sketch_json(text.str());
}

/// inkshaped in `mode` (contour: completing only when told), fed by a QueueSource of `device`.
struct BenchDaemon {
  BenchDaemon(const std::string& tag, const host::DeviceInfo& device, const std::string& mode = "contour")
      : socket(
            (std::filesystem::temp_directory_path() / ("inkshape_bench_" + tag + std::to_string(::getpid()) + ".sock"))
                .string()) {
    auto source = std::make_unique<QueueSource>(device);
    src = source.get();
    host::DaemonOptions o;
    o.socket = socket;
    o.mode = mode;
    o.complete_after_s = 0;
    daemon = std::make_unique<host::Daemon>(o, [](host::LogLevel, const std::string&) {});
    started = static_cast<bool>(daemon->start(std::move(source)));
  }
  std::string socket;
  QueueSource* src = nullptr;
  std::unique_ptr<host::Daemon> daemon;
  bool started = false;
};

// Contour mode (seed §3.4): pen-up of the bean's stroke -> the overlay with its hidden contours
// received by the viewer (the drawing is completed at once). An undo from the viewer clears the
// drawing between iterations.
void BM_PenUpToContourOverlay(benchmark::State& state) {
  const auto [dev, reports] = played(replay::synthesize_trace(bundled_sketch("bean"), {}));
  BenchDaemon d("c", dev);
  if (!d.started) return state.SkipWithError("daemon did not start");
  QueueSource* src = d.src;
  const int fd = connect_to(d.socket);
  protocol::FrameReader reader;
  // Frames until `done` holds for one; the time of the pen-up report before it.
  auto receive_until = [&](auto done, Clock::time_point& pen_up) -> bool {
    while (true) {
      std::uint8_t buf[1 << 16];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) return false;
      const Clock::time_point now = Clock::now();
      reader.feed(std::span(buf, static_cast<std::size_t>(n)));
      while (true) {
        auto f = reader.next();
        if (!f || !f->has_value()) break;
        if (auto* ink = std::get_if<protocol::Ink>(&**f); ink && ink->state == protocol::Ink::State::ended)
          pen_up = src->last_before(now);
        if (done(**f)) {
          pen_up = pen_up == Clock::time_point{} ? now : pen_up;
          state.SetIterationTime(std::chrono::duration<double>(now - pen_up).count());
          return true;
        }
      }
    }
  };
  std::vector<double> ms;
  for (auto _ : state) {
    src->push(reports);
    Clock::time_point pen_up{};
    const bool ok = receive_until(
        [](const protocol::Frame& f) {
          const auto* ov = std::get_if<protocol::Overlay>(&f);
          return ov && ov->curves.size() > 1;
        },
        pen_up);
    if (!ok) {
      state.SkipWithError("connection lost");
      break;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - pen_up).count());
    const std::vector<std::uint8_t> undo = protocol::encode(protocol::Command{protocol::Command::Kind::undo, ""});
    if (::send(fd, undo.data(), undo.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(undo.size())) break;
    Clock::time_point ignored{};
    receive_until([](const protocol::Frame& f) { return std::holds_alternative<protocol::Overlay>(f); }, ignored);
  }
  ::close(fd);
  std::sort(ms.begin(), ms.end());
  state.counters["pen_up_to_overlay_median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
}
BENCHMARK(BM_PenUpToContourOverlay)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

/// A viewer's socket: frames until `done` holds for one; false when the daemon went away.
struct BenchViewer {
  explicit BenchViewer(int socket) : fd(socket) {}
  int fd = -1;
  protocol::FrameReader reader;
  template <class Done>
  bool until(Done done) {
    while (true) {
      // Frames a previous call left in the reader first: they may be all that is coming.
      while (true) {
        auto f = reader.next();
        if (!f || !f->has_value()) break;
        if (done(**f)) return true;
      }
      std::uint8_t buf[1 << 16];
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) return false;
      reader.feed(std::span(buf, static_cast<std::size_t>(n)));
    }
  }
  bool send(const protocol::Frame& f) const {
    const auto b = protocol::encode(f);
    return ::send(fd, b.data(), b.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(b.size());
  }
};

/// The overlay shows a handle centred at `p`: the surface of that position has been sent before it.
bool shows_handle_at(const protocol::Frame& f, const Eigen::Vector2d& p) {
  const auto* ov = std::get_if<protocol::Overlay>(&f);
  if (!ov) return false;
  for (const auto& c : ov->curves) {
    if (c.label != 4 || c.points.size() != 5) continue;
    const Eigen::Vector2d centre((c.points[0][0] + c.points[2][0]) / 2, (c.points[0][1] + c.points[2][1]) / 2);
    if ((centre - p).norm() < 1e-3) return true;
  }
  return false;
}

// Dragging the bean's hidden control point from a viewer (seed §3.8). `burst` = 1: one position
// sent -> its surface (mesh frame, then the overlay with the point there) received. `burst` = 20:
// 20 positions 5 ms apart (a 200 Hz pen) -> the surface of the last received, measured from the
// last one sent: coalescing keeps it near one update, however long the burst.
void BM_HandleDragToSurface(benchmark::State& state) {
  const core::Sketch bean = bundled_sketch("bean");
  const auto [dev, reports] = played(replay::synthesize_trace(bean, {}));
  BenchDaemon d("d", dev);
  if (!d.started) return state.SkipWithError("daemon did not start");
  BenchViewer viewer(connect_to(d.socket));
  d.src->push(reports);
  const auto is_mesh = [](const protocol::Frame& f) { return std::holds_alternative<protocol::MeshFrame>(f); };
  // The drawing is in the session once its overlay (with the hidden contours) is out.
  viewer.until([](const protocol::Frame& f) {
    const auto* ov = std::get_if<protocol::Overlay>(&f);
    return ov && ov->curves.size() > 1;
  });
  if (!viewer.send(protocol::Command{protocol::Command::Kind::complete, ""}) || !viewer.until(is_mesh))
    return state.SkipWithError("no surface");
  const core::ControlPointMove h = core::movable_control_points(core::complete_figure(bean).configurations[0]).at(2);
  const auto burst = static_cast<int>(state.range(0));
  std::vector<double> ms;
  int k = 0;
  for (auto _ : state) {
    Eigen::Vector2d last;
    Clock::time_point sent;
    for (int b = 0; b < burst; ++b, ++k) {
      if (b > 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      // Unique to each send: an overlay of an earlier one, still unread, is not taken for it.
      last = h.position + Eigen::Vector2d(1 + k % 6 + 0.01 * k, -(k % 4));
      sent = Clock::now();
      viewer.send(protocol::HandleDrag{static_cast<float>(h.position.x()), static_cast<float>(h.position.y()),
                                       static_cast<float>(last.x()), static_cast<float>(last.y()),
                                       protocol::HandleDrag::State::moving});
    }
    if (!viewer.until([&](const protocol::Frame& f) { return shows_handle_at(f, last); }))
      return state.SkipWithError("connection lost");
    const double t = std::chrono::duration<double>(Clock::now() - sent).count();
    state.SetIterationTime(t);
    ms.push_back(t * 1e3);
  }
  viewer.send(protocol::HandleDrag{0, 0, 0, 0, protocol::HandleDrag::State::cancelled});
  ::close(viewer.fd);
  std::sort(ms.begin(), ms.end());
  state.counters["drag_to_surface_median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
}
BENCHMARK(BM_HandleDragToSurface)->Arg(1)->Arg(20)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

/// The curve (label 5) of a curves-mode overlay, or null.
const protocol::Overlay::Curve* overlay_curve(const protocol::Frame& f) {
  const auto* ov = std::get_if<protocol::Overlay>(&f);
  if (!ov) return nullptr;
  for (const auto& c : ov->curves)
    if (c.label == 5) return &c;
  return nullptr;
}

// Curves mode (seed ch. 5): pen-up -> the overlay with the new curve received by the viewer.
// Arg 0: a backbone of about 200 points (a 330 px stroke at the pen's 200 Hz, drawn in 1 s). Arg 1:
// its redraw after the viewer turned the view 60° (the seed's epipolar matching, the monotone one).
// An undo from the viewer takes the stroke back between iterations.
void BM_PenUpToCurveOverlay(benchmark::State& state) {
  const bool redraw = state.range(0) == 1;
  core::Sketch tail{{}, core::Mode::curves, {core::Stroke{}}};
  for (int k = 0; k <= 200; ++k)
    tail.strokes[0].points.push_back({530 + 330.0 * k / 200, 384 - 30 * std::sin(2 * M_PI * k / 200), 1, k / 200.0});
  tail.strokes[0].has_time = true;
  const auto [dev, reports] = played(replay::synthesize_trace(tail, {}));
  BenchDaemon d(redraw ? "r" : "b", dev, "curves");
  if (!d.started) return state.SkipWithError("daemon did not start");
  BenchViewer viewer(connect_to(d.socket));
  const auto is_status = [](const protocol::Frame& f) { return std::holds_alternative<protocol::StatusMessage>(f); };
  viewer.until(is_status);  // welcomed: the ink the pen sends from now on reaches this viewer
  if (redraw) {
    d.src->push(reports);
    if (!viewer.until([](const protocol::Frame& f) { return overlay_curve(f) != nullptr; }))
      return state.SkipWithError("no backbone");
    protocol::ViewCamera turned;
    const double c = std::cos(M_PI / 3), s = std::sin(M_PI / 3);
    turned.rotation = {
        1, 0, 0, 0, static_cast<float>(c), static_cast<float>(-s), 0, static_cast<float>(s), static_cast<float>(c)};
    viewer.send(turned);
    viewer.until([](const protocol::Frame& f) {
      const auto* st = std::get_if<protocol::StatusMessage>(&f);
      return st && st->text.find("redraw") != std::string::npos;
    });
  }
  std::vector<double> ms;
  for (auto _ : state) {
    d.src->push(reports);
    if (!viewer.until([](const protocol::Frame& f) {
          const auto* ink = std::get_if<protocol::Ink>(&f);
          return ink && ink->state == protocol::Ink::State::ended;
        }))
      return state.SkipWithError("connection lost");
    const Clock::time_point pen_up = d.src->last_before(Clock::now());
    if (!viewer.until([](const protocol::Frame& f) { return overlay_curve(f) != nullptr; }))
      return state.SkipWithError("connection lost");
    const double t = std::chrono::duration<double>(Clock::now() - pen_up).count();
    state.SetIterationTime(t);
    ms.push_back(t * 1e3);
    viewer.send(protocol::Command{protocol::Command::Kind::undo, ""});
    viewer.until([&](const protocol::Frame& f) {  // the undo's overlay: the backbone's lines, or nothing
      const auto* ov = std::get_if<protocol::Overlay>(&f);
      return ov && (redraw ? ov->curves.size() > 1 : ov->curves.empty());
    });
  }
  ::close(viewer.fd);
  std::sort(ms.begin(), ms.end());
  state.counters["pen_up_to_curve_overlay_median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
}
BENCHMARK(BM_PenUpToCurveOverlay)->Arg(0)->Arg(1)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
