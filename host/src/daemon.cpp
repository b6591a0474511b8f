#include "inkshape/host/daemon.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/control_points.h"
#include "inkshape/core/io/scene_export.h"
#include "inkshape/core/io/session_json.h"
#include "inkshape/core/scene/picking.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"
#include "inkshape/host/mesh_server.h"
#include "inkshape/host/pen_gestures.h"
#include "inkshape/host/pen_pipeline.h"
#include "inkshape/host/quirks.h"
#include "inkshape/host/scene_frames.h"
#include "inkshape/host/scene_writer.h"
#include "inkshape/util/text_file.h"

namespace inkshape::host {

namespace {

// Work for the model thread.
struct Work {
  enum class Kind { gesture, command, input_ended } kind = Kind::gesture;
  Gesture gesture;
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
  void poke() { push({Work::Kind::command, {}}); }
  // Blocks until there is work, stop, or `timeout` passed (no polling: an idle daemon sleeps).
  // Returns false on stop; `w` is left empty on a timeout.
  bool pop(std::optional<Work>& w, const std::atomic<bool>& stop, std::chrono::milliseconds timeout) {
    std::unique_lock lock(m_);
    cv_.wait_for(lock, timeout, [&] { return !q_.empty() || stop; });
    w.reset();
    if (q_.empty()) return !stop;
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

}  // namespace

using Clock = std::chrono::steady_clock;

struct Daemon::Impl {
  Impl(DaemonOptions o, LogSink log)
      : o_(std::move(o)),
        log_(std::move(log)),
        writer_({{}, [this](const std::string& m) { log_(LogLevel::error, m); }}) {}

  Expected<void> start(std::unique_ptr<PenSource> source) {
    int w = 0, h = 0;
    if (std::sscanf(o_.canvas.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16)
      return make_error("--canvas needs WxH");
    session_options_.canvas = {w, h};
    session_ = std::make_unique<core::Session>(session_options_);
    GestureConfig gc;
    auto b = parse_button_action(o_.barrel), sb = parse_button_action(o_.secondary_barrel);
    if (!b || !sb) return make_error("button actions are none, drag, undo, redo, next_mode or complete");
    const std::optional<core::Mode> mode = core::parse_mode(o_.mode);
    if (!mode || *mode == core::Mode::curves) return make_error("--mode is blobs or contour");
    if (*mode != core::Mode::blobs) session_->apply(core::op::ModeOp{*mode});
    gc.barrel = *b;
    gc.secondary_barrel = *sb;
    gestures_ = GestureMapper(gc);
    normalizer_.canvas = {w, h};
    normalizer_.active_area = o_.active_area;
    normalizer_.curve = o_.pressure_curve;
    auto quirks = load_quirks_dir(o_.quirks_dir.empty() ? default_quirks_dir() : o_.quirks_dir);
    if (!quirks) return quirks.error();
    quirks_ = std::move(*quirks);
    source_ = std::move(source);
    if (!source_) return make_error("no pen source");
    open_pipelines();
    if (!o_.export_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o_.export_dir, ec);
      if (ec) return make_error("cannot create export folder " + o_.export_dir + ": " + ec.message());
    }
    MeshServerOptions mo;
    mo.socket_path = o_.socket;
    mo.on_command = [this] { queue_.poke(); };
    auto server = MeshServer::start(mo, [this](LogLevel l, const std::string& m) { log_(l, m); });
    if (!server) return server.error();
    server_ = std::move(*server);
    log_(LogLevel::info, "serving on " + o_.socket);
    status("ready");
    model_ = std::thread([this] { model_loop(); });
    input_ = std::thread([this] { input_loop(); });
    return Ok{};
  }

  void shutdown() {
    if (!server_) return;
    stop_ = true;
    queue_.wake_all();
    if (input_.joinable()) input_.join();
    if (model_.joinable()) model_.join();
    export_scene();  // the last scene is written
    writer_.flush();
    server_->flush(std::chrono::milliseconds(2000));
    server_.reset();  // closes clients, removes the socket
    log_(LogLevel::info, "stopped");
  }

  // Pipelines for the source's devices that have none yet (at start, and as tablets are plugged in).
  void open_pipelines() {
    for (std::size_t i = pipelines_.size(); i < source_->devices().size(); ++i) {
      const DeviceInfo& d = source_->devices()[i];
      auto p = PenPipeline::create(d, quirks_, normalizer_);
      if (!p) {
        log_(LogLevel::warning, "device \"" + d.name + "\" ignored: " + p.error().message);
        pipelines_.emplace_back();
        continue;
      }
      log_(LogLevel::info, "pen: " + d.name);
      pipelines_.emplace_back(std::move(*p));
    }
  }

  void status(const std::string& text) {
    server_->publish(protocol::StatusMessage{std::string(core::mode_name(session_->mode())), text});
  }

  // The pen path: never waits on the model, a viewer or the disk.
  void input_loop() {
    std::vector<StrokeEvent> events;
    std::vector<Gesture> gestures;
    std::uint32_t stroke_id = 0;
    while (!stop_) {
      const ReadResult r = source_->read(100);
      events.clear();
      if (r.status == ReadResult::Kind::end_of_stream) {
        // A trace that stops mid-stroke is a device lost mid-stroke: the stroke is cancelled.
        for (auto& p : pipelines_)
          if (p) p->device_lost(events);
        for (const StrokeEvent& e : events)
          if (e.type == StrokeEvent::Type::cancelled) {
            log_(LogLevel::info, "stroke cancelled: the input ended mid-stroke");
            server_->publish(protocol::Ink{stroke_id, protocol::Ink::State::cancelled, {}});
          }
        log_(LogLevel::info, "input ended");
        queue_.push({Work::Kind::input_ended, {}});
        return;
      }
      if (r.status == ReadResult::Kind::device_lost) {
        log_(LogLevel::warning, "device lost: " + r.message);
        if (r.device < pipelines_.size() && pipelines_[r.device]) pipelines_[r.device]->device_lost(events);
      } else if (r.status == ReadResult::Kind::device_added) {
        if (source_->devices().size() > pipelines_.size()) {
          log_(LogLevel::info, "tablet connected: " + r.message);
          open_pipelines();  // the new devices
        } else {
          log_(LogLevel::info, "device back: " + r.message);
        }
      } else if (r.status == ReadResult::Kind::report) {
        last_pen_ = Clock::now().time_since_epoch().count();
        if (r.report.device >= pipelines_.size() || !pipelines_[r.report.device]) continue;
        if (auto s = pipelines_[r.report.device]->feed(r.report.bytes, r.report.t, events); !s)
          log_(LogLevel::debug, "report ignored: " + s.error().message);
      }
      for (const StrokeEvent& e : events) {
        using T = StrokeEvent::Type;
        if (e.type == T::began) {
          ++stroke_id;
        }
        if (e.type == T::began || e.type == T::moved) {
          protocol::Ink ink{stroke_id, protocol::Ink::State::drawing, {}};
          ink.points.push_back(
              {static_cast<float>(e.point.x), static_cast<float>(e.point.y), static_cast<float>(e.point.pressure)});
          server_->publish(std::move(ink));
        } else if (e.type == T::ended || e.type == T::cancelled) {
          server_->publish(protocol::Ink{
              stroke_id, e.type == T::ended ? protocol::Ink::State::ended : protocol::Ink::State::cancelled, {}});
          if (e.type == T::cancelled) log_(LogLevel::info, "stroke cancelled (pen left or device lost)");
        }
        gestures.clear();
        gestures_.feed(e, gestures);
        for (auto& g : gestures) queue_.push({Work::Kind::gesture, std::move(g)});
      }
    }
  }

  // Applies one operation; a failure is logged and shown, and the daemon goes on. What the
  // operation has to say (a contour drawing's completion) goes to the status line.
  bool apply(const core::Operation& op) {
    try {
      const core::OperationResult r = session_->apply(op);
      log_(LogLevel::info, r.operation + " (" + std::to_string(static_cast<int>(r.milliseconds)) + " ms)" +
                               (r.message.empty() ? "" : ": " + r.message));
      if (!r.message.empty()) status(r.message);
      return true;
    } catch (const std::exception& e) {
      log_(LogLevel::warning, core::operation_name(op) + " ignored: " + e.what());
      status(core::operation_name(op) + " ignored: " + e.what());
      return false;
    }
  }

  /// Contour mode (seed §3.5-3.7): builds the drawing in progress, once per drawing (a drawing
  /// that cannot be completed says why and waits for more strokes).
  void complete_drawing() {
    if (session_->mode() != core::Mode::contour || session_->contour_strokes().empty()) return;
    if (completion_tried_ == session_->log().size()) return;
    completion_tried_ = session_->log().size();
    apply(core::op::Complete{});
  }

  /// The pen has been away complete_after_s: the drawing is done.
  bool complete_if_pen_away() {
    if (o_.complete_after_s <= 0 || session_->mode() != core::Mode::contour) return false;
    const auto away = Clock::now() - Clock::time_point(Clock::duration(last_pen_.load()));
    if (away < std::chrono::duration<double>(o_.complete_after_s)) return false;
    const std::size_t before = session_->log().size();
    complete_drawing();
    return session_->log().size() != before;
  }

  void switch_mode(core::Mode m) {
    if (session_->mode() != m) apply(core::op::ModeOp{m});
  }

  void handle(const Gesture& g) {
    const core::Scene& scene = session_->scene();
    const core::View& view = session_->view();
    if (auto* d = std::get_if<gesture::Draw>(&g)) {
      if (session_->mode() == core::Mode::contour)
        apply(core::op::ContourStroke{d->stroke});
      else
        apply(core::op::StrokeOp{d->stroke});
    } else if (auto* e = std::get_if<gesture::Erase>(&g)) {
      const core::PartId id = core::part_at(scene, view, e->x, e->y);
      if (id != core::kNoPart) apply(core::op::Delete{id});
    } else if (auto* drag = std::get_if<gesture::Drag>(&g)) {
      const core::PartId id = core::part_at(scene, view, drag->x0, drag->y0);
      if (id != core::kNoPart)
        apply(core::op::Translate{id, drag->x1 - drag->x0, drag->y1 - drag->y0, false, {drag->x0, drag->y0}});
    } else if (std::holds_alternative<gesture::Undo>(g))
      apply(core::op::Undo{});
    else if (std::holds_alternative<gesture::Redo>(g))
      apply(core::op::Redo{});
    else if (std::holds_alternative<gesture::NextMode>(g))
      switch_mode(session_->mode() == core::Mode::blobs ? core::Mode::contour : core::Mode::blobs);
    else if (std::holds_alternative<gesture::Complete>(g))
      complete_drawing();
  }

  void handle_commands() {
    for (const auto& c : server_->take_commands()) {
      using K = protocol::Command::Kind;
      if (c.kind == K::undo)
        apply(core::op::Undo{});
      else if (c.kind == K::redo)
        apply(core::op::Redo{});
      else if (c.kind == K::export_scene)
        export_scene(c.argument);
      else if (c.kind == K::complete) {
        completion_tried_ = static_cast<std::size_t>(-1);  // asked for: try again even if it failed before
        if (session_->mode() != core::Mode::contour || session_->contour_strokes().empty())
          status("nothing to complete: draw contours in contour mode first");
        complete_drawing();
      } else if (c.kind == K::mode) {
        const std::optional<core::Mode> m =
            c.argument == "next" ? (session_->mode() == core::Mode::blobs ? core::Mode::contour : core::Mode::blobs)
                                 : core::parse_mode(c.argument);
        if (m)
          switch_mode(*m);
        else
          status("no mode \"" + c.argument + "\" (blobs, contour, curves)");
      } else {
        choose_alternative(c.argument);
      }
    }
  }

  /// The viewer's choose_alternative command: "next" cycles, a number (1 the best) picks, on the
  /// selected contour surface (seed §3.8).
  void choose_alternative(const std::string& argument) {
    const core::PartId id = session_->selected();
    const core::ContourPayload* c =
        id != core::kNoPart && session_->scene().contains(id) ? session_->scene().part(id).contour() : nullptr;
    if (!c) return status("select a contour surface to choose its alternative");
    int k = 0;
    if (argument == "next" || argument.empty())
      k = c->alternative + 1;
    else if (std::sscanf(argument.c_str(), "%d", &k) == 1)
      k -= 1;
    if (!apply(core::op::ChooseAlternative{id, k}) && argument == "next") apply(core::op::ChooseAlternative{id, 0});
  }

  /// Contour mode's drawing in progress as the viewer's overlay (docs/protocol.md, overlay): the
  /// visible contours drawn, and the best completion's hidden contours with their labels and hidden
  /// cusps. With no drawing in progress and a contour surface selected where it was built, its
  /// hidden contours and their Bezier control points as handles (seed §3.8). Sent on change.
  void publish_overlay() {
    const std::vector<core::Stroke>& drawn = session_->contour_strokes();
    const core::Part* selected = nullptr;
    if (session_->selected() != core::kNoPart && session_->scene().contains(session_->selected()))
      selected = &session_->scene().part(session_->selected());
    const core::ContourPayload* surface = selected ? selected->contour() : nullptr;
    if (surface && !session_->scene()
                        .world_transform(selected->id)
                        .isApprox(Eigen::Isometry3d(Eigen::Translation3d(surface->built_at))))
      surface = nullptr;  // moved or turned: its drawing no longer lies under it
    const void* shape = surface ? selected->shape.get() : nullptr;
    if (drawn == overlay_of_ && shape == overlay_shape_) return;
    overlay_of_ = drawn;
    overlay_shape_ = shape;
    protocol::Overlay ov;
    for (const core::Stroke& st : drawn) {
      protocol::Overlay::Curve c{0, {}};
      for (const auto& p : st.points) c.points.push_back({static_cast<float>(p.x), static_cast<float>(p.y)});
      ov.curves.push_back(std::move(c));
    }
    try {
      if (!drawn.empty()) {
        add_hidden_contours(completed(drawn).configurations.front().drawing, ov);
      } else if (surface) {
        core::FiguralCompletion f = completed(surface->strokes);
        core::apply_control_point_moves(f, surface->alternative, surface->moves);
        const core::CompletionConfiguration& c = f.configurations.at(static_cast<std::size_t>(surface->alternative));
        add_hidden_contours(c.drawing, ov);
        add_handles(c, ov);
      }
    } catch (const std::exception&) {
      // Not completable yet: the status line has said why; only the visible contours show.
    }
    server_->publish(std::move(ov));
  }

  core::FiguralCompletion completed(const std::vector<core::Stroke>& strokes) const {
    const core::Sketch sketch{session_->options().canvas, core::Mode::contour, strokes};
    return core::complete_figure(sketch, session_->options().contour.completion);
  }

  /// A square around each movable control point (label 4).
  static void add_handles(const core::CompletionConfiguration& c, protocol::Overlay& ov) {
    for (const core::HiddenContour& h : c.hidden)
      for (const core::CubicBezier& piece : h.pieces)
        for (int k : {1, 2}) {
          const float x = static_cast<float>(piece.p[static_cast<std::size_t>(k)].x());
          const float y = static_cast<float>(piece.p[static_cast<std::size_t>(k)].y()), r = 4;
          ov.curves.push_back({4, {{x - r, y - r}, {x + r, y - r}, {x + r, y + r}, {x - r, y + r}, {x - r, y - r}}});
        }
  }

  static void add_hidden_contours(const core::LabeledDrawing& d, protocol::Overlay& ov) {
    for (const core::DrawingEdge& e : d.edges) {
      if (!e.hidden) continue;
      protocol::Overlay::Curve c{static_cast<std::uint8_t>(std::min(e.label, 2)), {}};
      for (const auto& p : e.points) c.points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y())});
      ov.curves.push_back(std::move(c));
    }
    for (const core::DrawingVertex& v : d.vertices) {
      if (v.kind != core::VertexKind::hidden_cusp) continue;
      protocol::Overlay::Curve c{3, {}};  // a diamond around the hidden cusp
      const float x = static_cast<float>(v.position.x()), y = static_cast<float>(v.position.y()), r = 5;
      c.points = {{x + r, y}, {x, y + r}, {x - r, y}, {x, y - r}, {x + r, y}};
      ov.curves.push_back(std::move(c));
    }
  }

  void publish_changes(bool input_ended) {
    publish_overlay();
    const SceneChanges ch = scene_changes(session_->scene(), published_);
    for (core::PartId id : ch.removed) server_->publish_remove(id);
    for (core::PartId id : ch.changed) server_->publish_mesh(mesh_frame(session_->scene(), id));
    server_->publish(protocol::SceneEnd{static_cast<std::uint32_t>(session_->scene().size()), input_ended});
    const std::size_t drawn = session_->contour_strokes().size();
    status(std::to_string(session_->scene().size()) + " parts" +
           (drawn > 0 ? "; " + std::to_string(drawn) + " contours drawn" : "") + (input_ended ? "; input ended" : ""));
  }

  /// The scene and session as they are now, to `dir` (the export folder by default), written by
  /// the coalescing writer: the modeller never waits for the disk.
  void export_scene(const std::string& dir_override = {}, std::string session_name = "session.json",
                    std::vector<std::string> mesh_names = {"scene.glb", "scene.obj"}, bool archive = false) {
    const std::string dir = dir_override.empty() ? o_.export_dir : dir_override;
    if (dir.empty()) return;
    writer_.submit({dir, session_->scene(), session_->options().canvas, session_->log(), std::move(session_name),
                    std::move(mesh_names), !archive});
  }

  /// Kiosks (idle-reset): after idle_reset_s without the pen, the session is archived under a
  /// timestamped name, archives past archive_keep are deleted, and the scene is cleared.
  void reset_if_idle() {
    if (o_.idle_reset_s <= 0 || session_->log().empty()) return;
    const auto idle = Clock::now() - Clock::time_point(Clock::duration(last_pen_.load()));
    if (idle < std::chrono::duration<double>(o_.idle_reset_s)) return;
    std::string archived;
    if (!o_.export_dir.empty()) {
      const std::string stamp = timestamp();
      prune_archives(o_.archive_keep > 0 ? o_.archive_keep - 1 : 0);
      archived = "session-" + stamp + ".json";
      if (o_.archive_keep > 0) export_scene({}, archived, {"scene-" + stamp + ".glb"}, true);
    }
    session_ = std::make_unique<core::Session>(session_options_);
    publish_changes(false);
    char idle_s[32];
    std::snprintf(idle_s, sizeof idle_s, "%g", o_.idle_reset_s);
    log_(LogLevel::info, std::string("idle for ") + idle_s + " s: scene cleared" +
                             (archived.empty() ? std::string() : ", session archived as " + archived));
    status(archived.empty() ? "idle: scene cleared" : "idle: session archived as " + archived);
    export_scene();
  }

  /// Local time to the millisecond, sortable: 20261216-181230.123.
  static std::string timestamp() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    std::tm tm{};
    localtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y%m%d-%H%M%S", &tm);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
    char out[48];
    std::snprintf(out, sizeof out, "%s.%03d", b, static_cast<int>(ms));
    return out;
  }

  /// Deletes the oldest archived sessions (and their scenes) until `keep` are left.
  void prune_archives(std::size_t keep) {
    namespace fs = std::filesystem;
    std::vector<std::string> stamps;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(o_.export_dir, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("session-", 0) == 0 && n.size() > 13 && n.ends_with(".json"))
        stamps.push_back(n.substr(8, n.size() - 13));
    }
    std::sort(stamps.begin(), stamps.end());
    for (std::size_t k = 0; k + keep < stamps.size(); ++k) {
      fs::remove(fs::path(o_.export_dir) / ("session-" + stamps[k] + ".json"), ec);
      fs::remove(fs::path(o_.export_dir) / ("scene-" + stamps[k] + ".glb"), ec);
    }
  }

  void model_loop() {
    std::optional<Work> w;
    long tick_ms = o_.idle_reset_s > 0 ? std::clamp(static_cast<long>(o_.idle_reset_s * 250), 50L, 1000L) : 60'000L;
    if (o_.complete_after_s > 0)
      tick_ms = std::min(tick_ms, std::clamp(static_cast<long>(o_.complete_after_s * 250), 20L, 1000L));
    while (queue_.pop(w, stop_, std::chrono::milliseconds(tick_ms))) {
      if (!w) {
        if (complete_if_pen_away()) {
          publish_changes(false);
          export_scene();
        }
        reset_if_idle();
        continue;
      }
      handle_commands();
      if (w->kind == Work::Kind::gesture) handle(w->gesture);
      const bool ended = w->kind == Work::Kind::input_ended;
      if (ended) complete_drawing();  // the input is over: so is the drawing
      publish_changes(ended);
      export_scene();
      if (ended && o_.once) {
        writer_.flush();  // a --once run is finished when its files are
        finished_ = true;
        return;
      }
    }
  }

  DaemonOptions o_;
  LogSink log_;
  std::vector<Quirk> quirks_;
  NormalizerConfig normalizer_;
  std::unique_ptr<PenSource> source_;
  std::vector<std::optional<PenPipeline>> pipelines_;
  GestureMapper gestures_;
  std::unique_ptr<core::Session> session_;
  std::unique_ptr<MeshServer> server_;
  std::map<core::PartId, std::uint64_t> published_;
  WorkQueue queue_;
  core::SessionOptions session_options_;
  SceneWriter writer_;
  std::atomic<Clock::rep> last_pen_{Clock::now().time_since_epoch().count()};
  std::size_t completion_tried_ = static_cast<std::size_t>(-1);  // the session log's size at the last try
  std::vector<core::Stroke> overlay_of_;                         // the drawing the last overlay showed
  const void* overlay_shape_ = nullptr;                          // ... and the contour surface whose handles it showed
  std::atomic<bool> stop_{false}, finished_{false};
  std::thread model_, input_;
};

Daemon::Daemon(DaemonOptions options, LogSink log) : impl_(std::make_unique<Impl>(std::move(options), std::move(log))) {
  if (!impl_->log_) impl_->log_ = [](LogLevel, const std::string&) {};
}
Daemon::~Daemon() { impl_->shutdown(); }
Expected<void> Daemon::start(std::unique_ptr<PenSource> source) { return impl_->start(std::move(source)); }
bool Daemon::finished() const { return impl_->finished_; }
void Daemon::shutdown() { impl_->shutdown(); }

}  // namespace inkshape::host
