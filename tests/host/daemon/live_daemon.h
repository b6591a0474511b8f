#pragma once

// A daemon running in a test, fed by a scripted pen, in a folder of its own (the daemon tests).
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/host/daemon/daemon.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/replay/synth.h"

#include "socket_client.h"
#include "test_data.h"
#include "visitors_source.h"

namespace inkshape::host::test_daemon {

using Clock = std::chrono::steady_clock;

/// A live daemon in a folder of its own (export folder and socket) whose pen draws `visitors`, by
/// default in contour mode: the bean drawn once, then never the pen again (a tablet's input never
/// ends).
struct LiveDaemon {
  std::filesystem::path dir;
  DaemonOptions options;
  std::vector<std::string> log;
  std::mutex log_mutex;
  std::unique_ptr<Daemon> daemon;

  LiveDaemon(const std::string& name, double complete_after_s, const std::string& sketch = "bean")
      : LiveDaemon(
            name, complete_after_s,
            {replay::synthesize_trace(core::parse_sketch_json(test::read_file("sketches/" + sketch + ".json")))}) {}
  /// The daemon fed `visitors`, `gap` apart (the pen away all that time).
  LiveDaemon(const std::string& name, double complete_after_s, std::vector<host::Recording> visitors,
             std::chrono::milliseconds gap = std::chrono::milliseconds(100), const std::string& barrel = "drag",
             const std::string& mode = "contour")
      : dir(std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    options.socket = (dir / "s.sock").string();
    options.export_dir = (dir / "export").string();
    options.mode = mode;
    options.complete_after_s = complete_after_s;
    options.barrel = barrel;
    daemon = std::make_unique<Daemon>(options, [this](LogLevel, const std::string& m) {
      std::lock_guard lock(log_mutex);
      log.push_back(m);
    });
    auto pen = std::make_unique<test::VisitorsSource>(std::move(visitors), gap);
    source = pen.get();
    started = static_cast<bool>(daemon->start(std::move(pen)));
  }
  ~LiveDaemon() {
    daemon.reset();
    std::filesystem::remove_all(dir);
  }
  std::string session() const {
    std::error_code ec;
    const std::string path = options.export_dir + "/session.json";
    return std::filesystem::exists(path, ec) ? test::read_file_abs(path) : std::string();
  }
  /// Waits up to 15 s for the exported session to name the operation.
  bool wait_for_op(const std::string& op) const {
    const auto deadline = Clock::now() + std::chrono::seconds(15);
    const std::string key = "\"op\": \"" + op + "\"";
    while (Clock::now() < deadline && session().find(key) == std::string::npos)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return session().find(key) != std::string::npos;
  }
  /// A viewer connecting now: the curves per label of the first overlay it gets that `done` accepts.
  std::map<int, int> overlay_labels(const std::function<bool(const protocol::Overlay&)>& done) const {
    const int fd = test::connect_unix(options.socket);
    if (fd < 0) return {};
    const auto frames = test::read_frames_until(fd, [&](const protocol::Frame& f) {
      const auto* ov = std::get_if<protocol::Overlay>(&f);
      return ov && done(*ov);
    });
    ::close(fd);
    std::map<int, int> by_label;
    if (!frames.empty() && std::holds_alternative<protocol::Overlay>(frames.back()))
      for (const auto& c : std::get<protocol::Overlay>(frames.back()).curves) ++by_label[c.label];
    return by_label;
  }
  bool started = false;
  test::VisitorsSource* source = nullptr;  // owned by the daemon
};

/// The last mesh frame of `part` among a viewer's frames.
inline const protocol::MeshFrame* last_mesh(const std::vector<protocol::Frame>& frames, std::uint32_t part) {
  const protocol::MeshFrame* last = nullptr;
  for (const auto& f : frames)
    if (const auto* m = std::get_if<protocol::MeshFrame>(&f); m && m->part == part) last = m;
  return last;
}

/// Whether a frame ends a scene.
inline bool is_scene_end(const protocol::Frame& f) { return std::holds_alternative<protocol::SceneEnd>(f); }

}  // namespace inkshape::host::test_daemon
