// inkshaped: pens (tablets or a replayed trace) in, a modelling session, meshes out to viewers
// over a Unix socket and to an export folder. Threads: input (pen path: decode, strokes, live
// ink), model (the session; inflation takes tens of ms and must never stall the pen), the mesh
// server's own, and main (signals).
#include <signal.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "inkshape/core/errors.h"
#include "inkshape/core/picking.h"
#include "inkshape/core/scene_export.h"
#include "inkshape/core/session.h"
#include "inkshape/core/session_json.h"
#include "inkshape/host/atomic_file.h"
#include "inkshape/host/hid_pen_source.h"
#include "inkshape/host/mesh_server.h"
#include "inkshape/host/pen_gestures.h"
#include "inkshape/host/pen_pipeline.h"
#include "inkshape/host/quirks.h"
#include "inkshape/host/scene_frames.h"
#include "inkshape/replay/recording.h"
#include "inkshape/replay/trace_pen_source.h"

namespace {

using namespace inkshape;
using host::LogLevel;

struct Options {
  std::string replay;
  double speed = 1.0;
  bool once = false;
  std::string socket;
  std::string export_dir;
  std::string config;
  std::string log_level = "info";
  std::string canvas = "1024x768";
  std::string quirks_dir;
  std::string device;
  std::string barrel = "drag", secondary_barrel = "undo";
};

LogLevel g_level_for_parse(const std::string& s) {
  if (s == "error") return LogLevel::error;
  if (s == "warning") return LogLevel::warning;
  if (s == "debug") return LogLevel::debug;
  return LogLevel::info;
}

// Kiosk config: "key = value" lines, # comments; keys are the long option names.
std::string apply_config(const std::string& path, Options& o) {
  std::ifstream in(path);
  if (!in) return "cannot open config " + path;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const auto eq = line.find('=');
    auto trim = [](std::string s) {
      const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
      return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    };
    if (trim(line).empty()) continue;
    if (eq == std::string::npos) return path + ":" + std::to_string(n) + ": expected key = value";
    const std::string k = trim(line.substr(0, eq)), v = trim(line.substr(eq + 1));
    if (k == "canvas") o.canvas = v;
    else if (k == "export") o.export_dir = v;
    else if (k == "socket") o.socket = v;
    else if (k == "log-level") o.log_level = v;
    else if (k == "quirks") o.quirks_dir = v;
    else if (k == "device") o.device = v;
    else if (k == "barrel") o.barrel = v;
    else if (k == "secondary-barrel") o.secondary_barrel = v;
    else return path + ":" + std::to_string(n) + ": unknown key \"" + k + "\"";
  }
  return {};
}

class Log {
 public:
  explicit Log(LogLevel level) : level_(level) {}
  void operator()(LogLevel l, const std::string& m) const {
    if (l > level_) return;
    static const char* names[] = {"error", "warning", "info", "debug"};
    std::lock_guard lock(mutex_);
    std::fprintf(stderr, "inkshaped: %s: %s\n", names[static_cast<int>(l)], m.c_str());
  }

 private:
  LogLevel level_;
  mutable std::mutex mutex_;
};

// Work for the model thread.
struct Work {
  enum class Kind { gesture, command, input_ended } kind = Kind::gesture;
  host::Gesture gesture;
};

class WorkQueue {
 public:
  void push(Work w) {
    {
      std::lock_guard lock(m_);
      q_.push_back(std::move(w));
    }
    cv_.notify_one();
  }
  void poke() {
    push({Work::Kind::command, {}});
  }
  // Blocks until there is work or stop (no polling: an idle daemon sleeps).
  bool pop(Work& w, const std::atomic<bool>& stop) {
    std::unique_lock lock(m_);
    cv_.wait(lock, [&] { return !q_.empty() || stop; });
    if (q_.empty()) return false;
    w = std::move(q_.front());
    q_.pop_front();
    return true;
  }
  void wake_all() { cv_.notify_all(); }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Work> q_;
};

class Daemon {
 public:
  Daemon(Options o, const Log& log) : o_(std::move(o)), log_(log) {}

  int run() {
    int w = 0, h = 0;
    if (std::sscanf(o_.canvas.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16) return fail("--canvas needs WxH");
    core::SessionOptions so;
    so.canvas = {w, h};
    session_ = std::make_unique<core::Session>(so);
    host::GestureConfig gc;
    auto b = host::parse_button_action(o_.barrel), sb = host::parse_button_action(o_.secondary_barrel);
    if (!b || !sb) return fail("button actions are none, drag, undo, redo or next_mode");
    gc.barrel = *b;
    gc.secondary_barrel = *sb;
    gestures_ = host::GestureMapper(gc);
    normalizer_.canvas = {w, h};

    auto quirks = host::load_quirks_dir(o_.quirks_dir.empty() ? host::default_quirks_dir() : o_.quirks_dir);
    if (!quirks) return fail(quirks.error().message);
    quirks_ = std::move(*quirks);
    if (auto err = open_source(); !err.empty()) return fail(err);
    if (!o_.export_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o_.export_dir, ec);
      if (ec) return fail("cannot create export folder " + o_.export_dir + ": " + ec.message());
    }
    host::MeshServerOptions mo;
    mo.socket_path = o_.socket;
    mo.on_command = [this] { queue_.poke(); };
    auto server = host::MeshServer::start(mo, [this](LogLevel l, const std::string& m) { log_(l, m); });
    if (!server) return fail(server.error().message);
    server_ = std::move(*server);
    log_(LogLevel::info, "serving on " + o_.socket);
    status("ready");

    std::thread model([this] { model_loop(); });
    std::thread input([this] { input_loop(); });
    // Main thread: wait for a signal or the end of a --once run.
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    while (!finished_) {
      timespec ts{0, 200'000'000};
      const int sig = sigtimedwait(&set, nullptr, &ts);
      if (sig == SIGINT || sig == SIGTERM) {
        log_(LogLevel::info, std::string("signal ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + ": shutting down");
        break;
      }
    }
    stop_ = true;
    queue_.wake_all();
    input.join();
    model.join();
    export_scene();  // the last scene is written
    server_->flush(std::chrono::milliseconds(2000));
    server_.reset();  // closes clients, removes the socket
    log_(LogLevel::info, "stopped");
    return 0;
  }

 private:
  int fail(const std::string& m) {
    log_(LogLevel::error, m);
    return 1;
  }

  std::string open_source() {
    if (!o_.replay.empty()) {
      auto text = replay::read_text_file(o_.replay);
      if (!text) return text.error().message;
      auto rec = replay::parse_trace(*text);
      if (!rec) return o_.replay + ": " + rec.error().message;
      replay::PlaybackOptions po;
      po.speed = o_.speed;
      source_ = std::make_unique<replay::TracePenSource>(std::move(*rec), po);
    } else {
      host::HidOpenOptions ho;
      if (!o_.device.empty()) ho.path = o_.device;
      ho.quirks = quirks_;
      auto src = host::HidPenSource::open(ho);
      if (!src) return src.error().message + " (use --replay TRACE to play a recording instead)";
      if (!(*src)->init_warning().empty()) log_(LogLevel::warning, (*src)->init_warning());
      source_ = std::move(*src);
    }
    for (const host::DeviceInfo& d : source_->devices()) {
      auto p = host::PenPipeline::create(d, quirks_, normalizer_);
      if (!p) {
        log_(LogLevel::warning, "device \"" + d.name + "\" ignored: " + p.error().message);
        pipelines_.emplace_back();
        continue;
      }
      log_(LogLevel::info, "pen: " + d.name);
      pipelines_.emplace_back(std::move(*p));
    }
    return {};
  }

  void status(const std::string& text) { server_->publish(host::protocol::Status{"blobs", text}); }

  // The pen path: never waits on the model, a viewer or the disk.
  void input_loop() {
    std::vector<host::StrokeEvent> events;
    std::vector<host::Gesture> gestures;
    std::uint32_t stroke_id = 0;
    std::size_t sent_points = 0;
    while (!stop_) {
      const host::ReadResult r = source_->read(100);
      events.clear();
      if (r.status == host::ReadResult::Status::end_of_stream) {
        // A trace that stops mid-stroke is a device lost mid-stroke: the stroke is cancelled.
        for (auto& p : pipelines_) if (p) p->device_lost(events);
        for (const host::StrokeEvent& e : events)
          if (e.type == host::StrokeEvent::Type::cancelled) {
            log_(LogLevel::info, "stroke cancelled: the input ended mid-stroke");
            server_->publish(host::protocol::Ink{stroke_id, host::protocol::Ink::State::cancelled, {}});
          }
        log_(LogLevel::info, "input ended");
        queue_.push({Work::Kind::input_ended, {}});
        return;
      }
      if (r.status == host::ReadResult::Status::device_lost) {
        log_(LogLevel::warning, "device lost: " + r.message);
        for (auto& p : pipelines_) if (p) p->device_lost(events);
      } else if (r.status == host::ReadResult::Status::device_added) {
        log_(LogLevel::info, "device back: " + r.message);
      } else if (r.status == host::ReadResult::Status::report) {
        if (r.report.device >= pipelines_.size() || !pipelines_[r.report.device]) continue;
        if (auto s = pipelines_[r.report.device]->feed(r.report.bytes, r.report.t, events); !s)
          log_(LogLevel::debug, "report ignored: " + s.error().message);
      }
      for (const host::StrokeEvent& e : events) {
        using T = host::StrokeEvent::Type;
        if (e.type == T::began) {
          ++stroke_id;
          sent_points = 0;
        }
        if (e.type == T::began || e.type == T::moved) {
          host::protocol::Ink ink{stroke_id, host::protocol::Ink::State::drawing, {}};
          ink.points.push_back({static_cast<float>(e.point.x), static_cast<float>(e.point.y), static_cast<float>(e.point.pressure)});
          ++sent_points;
          server_->publish(std::move(ink));
        } else if (e.type == T::ended || e.type == T::cancelled) {
          server_->publish(host::protocol::Ink{stroke_id, e.type == T::ended ? host::protocol::Ink::State::ended
                                                                             : host::protocol::Ink::State::cancelled, {}});
          if (e.type == T::cancelled) log_(LogLevel::info, "stroke cancelled (pen left or device lost)");
        }
        gestures.clear();
        gestures_.feed(e, gestures);
        for (auto& g : gestures) queue_.push({Work::Kind::gesture, std::move(g)});
      }
    }
  }

  // Applies one operation; a failure is logged and shown, and the daemon goes on.
  bool apply(const core::Operation& op) {
    try {
      const core::OperationResult r = session_->apply(op);
      log_(LogLevel::info, r.operation + " (" + std::to_string(static_cast<int>(r.milliseconds)) + " ms)");
      return true;
    } catch (const std::exception& e) {
      log_(LogLevel::warning, core::operation_name(op) + " ignored: " + e.what());
      status(core::operation_name(op) + " ignored: " + e.what());
      return false;
    }
  }

  void handle(const host::Gesture& g) {
    const core::Scene& scene = session_->scene();
    const core::View& view = session_->view();
    if (auto* d = std::get_if<host::gesture::Draw>(&g)) apply(core::op::StrokeOp{d->stroke});
    else if (auto* e = std::get_if<host::gesture::Erase>(&g)) {
      const core::PartId id = core::part_at(scene, view, e->x, e->y);
      if (id != core::kNoPart) apply(core::op::Delete{id});
    } else if (auto* d = std::get_if<host::gesture::Drag>(&g)) {
      const core::PartId id = core::part_at(scene, view, d->x0, d->y0);
      if (id != core::kNoPart) apply(core::op::Translate{id, d->x1 - d->x0, d->y1 - d->y0, false, {d->x0, d->y0}});
    } else if (std::holds_alternative<host::gesture::Undo>(g)) apply(core::op::Undo{});
    else if (std::holds_alternative<host::gesture::Redo>(g)) apply(core::op::Redo{});
    else if (std::holds_alternative<host::gesture::NextMode>(g)) status("only blobs mode is available in this version");
  }

  void handle_commands() {
    for (const auto& c : server_->take_commands()) {
      using K = host::protocol::Command::Kind;
      if (c.kind == K::undo) apply(core::op::Undo{});
      else if (c.kind == K::redo) apply(core::op::Redo{});
      else if (c.kind == K::export_scene) export_scene(c.argument);
      else if (c.kind == K::mode) status(c.argument == "blobs" ? "mode: blobs" : "mode \"" + c.argument + "\" is not available yet");
      else status("no alternative completions in blobs mode");
    }
  }

  void publish_changes(bool input_ended) {
    const host::SceneChanges ch = host::scene_changes(session_->scene(), published_);
    for (core::PartId id : ch.removed) server_->publish_remove(id);
    for (core::PartId id : ch.changed) server_->publish_mesh(host::mesh_frame(session_->scene(), id));
    server_->publish(host::protocol::SceneEnd{static_cast<std::uint32_t>(session_->scene().size()), input_ended});
    status(std::to_string(session_->scene().size()) + " parts" + (input_ended ? "; input ended" : ""));
  }

  void export_scene(const std::string& dir_override = {}) {
    const std::string dir = dir_override.empty() ? o_.export_dir : dir_override;
    if (dir.empty()) return;
    std::lock_guard lock(export_mutex_);
    const std::string session_doc = core::to_session_json(session_->options().canvas, session_->log());
    if (auto s = host::write_file_atomic(dir + "/session.json", session_doc + "\n"); !s) log_(LogLevel::error, s.error().message);
    if (session_->scene().size() == 0) return;
    for (const char* name : {"scene.glb", "scene.obj"}) {
      try {
        const std::string path = dir + "/" + name;
        if (auto s = host::write_file_atomic(path, core::export_scene(session_->scene(), core::mesh_format_for(path))); !s)
          log_(LogLevel::error, s.error().message);
      } catch (const std::exception& e) {
        log_(LogLevel::error, std::string("export failed: ") + e.what());
      }
    }
  }

  void model_loop() {
    Work w;
    while (queue_.pop(w, stop_)) {
      handle_commands();
      if (w.kind == Work::Kind::gesture) handle(w.gesture);
      const bool ended = w.kind == Work::Kind::input_ended;
      publish_changes(ended);
      export_scene();
      if (ended) {
        input_ended_ = true;
        if (o_.once) {
          finished_ = true;
          return;
        }
      }
    }
  }

  Options o_;
  const Log& log_;
  std::vector<host::Quirk> quirks_;
  host::NormalizerConfig normalizer_;
  std::unique_ptr<host::PenSource> source_;
  std::vector<std::optional<host::PenPipeline>> pipelines_;
  host::GestureMapper gestures_;
  std::unique_ptr<core::Session> session_;
  std::unique_ptr<host::MeshServer> server_;
  std::map<core::PartId, std::uint64_t> published_;
  WorkQueue queue_;
  std::mutex export_mutex_;
  std::atomic<bool> stop_{false}, finished_{false}, input_ended_{false};
};

std::string default_socket() {
  const char* dir = std::getenv("XDG_RUNTIME_DIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/inkshape.sock";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inkshaped: pens in, a modelling session, meshes out to viewers (Unix socket) and an export folder"};
  Options o;
  o.socket = default_socket();
  app.add_option("--replay", o.replay, "play a hid-recorder or usbhid-dump trace instead of reading tablets");
  app.add_option("--speed", o.speed, "replay speed: 1 real time, 2 twice as fast, 0 as fast as possible")->capture_default_str();
  app.add_flag("--once", o.once, "exit when the replayed trace ends (after writing the scene)");
  app.add_option("--device", o.device, "the tablet's hidraw node (default: the first pen tablet found)");
  app.add_option("--socket", o.socket, "Unix socket viewers connect to (mode 0600)")->capture_default_str();
  app.add_option("--export", o.export_dir, "folder where scene.glb, scene.obj and session.json are written after each change");
  app.add_option("--config", o.config, "kiosk config file (key = value: canvas, export, socket, log-level, quirks, device, barrel, secondary-barrel)");
  app.add_option("--log-level", o.log_level, "error, warning, info or debug")->capture_default_str();
  app.add_option("--canvas", o.canvas, "canvas size WxH in pixels")->capture_default_str();
  app.add_option("--quirks", o.quirks_dir, "folder of .quirks files (default: the bundled ones)");
  app.add_option("--barrel", o.barrel, "what the barrel button does: drag, undo, redo, next_mode, none")->capture_default_str();
  app.add_option("--secondary-barrel", o.secondary_barrel, "what the second button does")->capture_default_str();
  // The config file is read first, so that command-line options override it.
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--config") {
      if (auto err = apply_config(argv[i + 1], o); !err.empty()) {
        std::fprintf(stderr, "inkshaped: error: %s\n", err.c_str());
        return 2;
      }
    }
  CLI11_PARSE(app, argc, argv);
  // Signals are taken by the main thread only (sigtimedwait); a viewer that vanishes must not
  // kill us with SIGPIPE.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  signal(SIGPIPE, SIG_IGN);
  const Log log(g_level_for_parse(o.log_level));
  return Daemon(o, log).run();
}
