#pragma once

// What the daemon benchmarks share (daemon_bench.cpp, daemon_edit_bench.cpp): a pen source the
// benchmark feeds at due times and that stamps each hand-out, an in-process daemon on its own
// socket, a viewer's end of that socket, and the figures (median, 99th percentile).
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

namespace inkshape::daemon_bench {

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

/// A client socket connected to `path`, retried for a second while the daemon starts.
inline int connect_to(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, path.c_str(), sizeof(a.sun_path) - 1);
  for (int i = 0; i < 100 && ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return fd;
}

/// A recording as the benchmark plays it: its pen, and its reports timed from the first.
inline std::pair<host::DeviceInfo, std::vector<std::pair<double, std::vector<std::uint8_t>>>> played(
    const host::Recording& rec) {
  std::vector<std::pair<double, std::vector<std::uint8_t>>> reports;
  for (const auto& e : rec.events)
    reports.emplace_back(static_cast<double>(e.time_us - rec.events[0].time_us) / 1e6, e.bytes);
  return {host::recorded_device_info(rec, 0), std::move(reports)};
}

/// The median (0 for none).
inline double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// The 99th percentile (0 for none).
inline double p99_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, v.size() * 99 / 100)];
}

/// Undoes the last operation from the viewer's socket and waits until the daemon removes its part.
inline bool undo_and_wait_for_removal(int fd, protocol::FrameReader& reader) {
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

/// A sketch of tests/data/sketches by name.
inline core::Sketch bundled_sketch(const std::string& name) {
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
inline bool shows_handle_at(const protocol::Frame& f, const Eigen::Vector2d& p) {
  const auto* ov = std::get_if<protocol::Overlay>(&f);
  if (!ov) return false;
  for (const auto& c : ov->curves) {
    if (c.label != 4 || c.points.size() != 5) continue;
    const Eigen::Vector2d centre((c.points[0][0] + c.points[2][0]) / 2, (c.points[0][1] + c.points[2][1]) / 2);
    if ((centre - p).norm() < 1e-3) return true;
  }
  return false;
}

/// The curve (label 5) of a curves-mode overlay, or null.
inline const protocol::Overlay::Curve* overlay_curve(const protocol::Frame& f) {
  const auto* ov = std::get_if<protocol::Overlay>(&f);
  if (!ov) return nullptr;
  for (const auto& c : ov->curves)
    if (c.label == 5) return &c;
  return nullptr;
}

}  // namespace inkshape::daemon_bench
