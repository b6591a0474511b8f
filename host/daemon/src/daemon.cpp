#include "inkshape/host/daemon/daemon.h"

#include <thread>

#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/counted.h"
#include "inkshape/host/daemon/blob_tool.h"
#include "inkshape/host/daemon/contour_tool.h"
#include "inkshape/host/daemon/curve_tool.h"
#include "inkshape/host/daemon/daemon_setup.h"
#include "inkshape/host/daemon/kiosk_reset.h"
#include "inkshape/host/daemon/pen_input.h"
#include "inkshape/host/daemon/scene_frames.h"
#include "inkshape/host/daemon/scene_writer.h"
#include "inkshape/host/pen/quirks.h"

#include "work_queue.h"

namespace inkshape::host {

using Clock = std::chrono::steady_clock;

/// The daemon routes: the pen thread's gestures and the viewers' requests go to the tool of the
/// session's mode (or, for what every mode shares, to the session), and what changed goes out.
struct Daemon::Impl final : ToolContext {
  Impl(DaemonOptions o, LogSink log)
      : o_(std::move(o)),
        log_(std::move(log)),
        writer_({{}, [this](const std::string& m) { log_(LogLevel::error, m); }}),
        kiosk_({o_.idle_reset_s, o_.archive_keep, o_.export_dir}) {}

  Expected<void> start(std::unique_ptr<PenSource> source) {
    auto setup = daemon_setup(o_);
    if (!setup) return setup.error();
    session_options_ = setup->session;
    tick_ = setup->tick;
    session_ = std::make_unique<core::Session>(session_options_);
    if (setup->mode != core::Mode::blobs) session_->apply(core::op::ModeOp{setup->mode});
    if (!source) return make_error("no pen source");
    MeshServerOptions mo;
    mo.socket_path = o_.socket;
    mo.on_command = [this] { queue_.poke(); };
    auto server = MeshServer::start(mo, [this](LogLevel l, const std::string& m) { log_(l, m); });
    if (!server) return server.error();
    server_ = std::move(*server);
    PenInput::Sinks sinks{[this](Gesture g) { queue_.push({Work::Kind::gesture, std::move(g)}); },
                          [this] { queue_.push({Work::Kind::input_ended, {}}); },
                          [this](protocol::Ink i) { server_->publish(std::move(i)); }, log_};
    pen_ = std::make_unique<PenInput>(std::move(source), std::move(setup->quirks), setup->normalizer,
                                      GestureMapper(setup->gestures), std::move(sinks));
    log_(LogLevel::info, "serving on " + o_.socket);
    status("ready");
    model_ = std::thread([this] { model_loop(); });
    input_ = std::thread([this] { pen_->run(stop_); });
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

  // ToolContext: what the tools ask of the daemon.
  core::Session& session() override { return *session_; }

  std::optional<core::OperationResult> apply(const core::Operation& op) override {
    // An undo or redo may take a tapped curve point away, a cylinder changes what it is.
    if (std::holds_alternative<core::op::Undo>(op) || std::holds_alternative<core::op::Redo>(op) ||
        std::holds_alternative<core::op::Cylinder>(op))
      for (ModeTool* t : tools()) t->forget_picks();
    try {
      core::OperationResult r = session_->apply(op);
      log_(LogLevel::info, r.operation + " (" + std::to_string(static_cast<int>(r.milliseconds)) + " ms)" +
                               (r.message.empty() ? "" : ": " + r.message));
      say(r.message);
      return r;
    } catch (const std::exception& e) {
      log_(LogLevel::warning, core::operation_name(op) + " ignored: " + e.what());
      say(core::operation_name(op) + " ignored: " + e.what());
      return std::nullopt;
    }
  }

  void status(const std::string& text) override {
    server_->publish(protocol::StatusMessage{std::string(core::mode_name(session_->mode())), text});
  }

  void say(const std::string& text) override {
    if (text.empty()) return;
    status(text);
    said_ = text;
  }

  void publish_overlay(protocol::Overlay overlay, const ModeTool& by) override {
    for (ModeTool* t : tools())
      if (t != &by) t->overlay_replaced();
    server_->publish(std::move(overlay));
  }

  void publish_preview(core::PartId id, const core::Mesh& mesh) override {
    server_->publish_mesh(mesh_frame(session_->scene(), id, mesh), part_info(session_->scene(), id));
    published_[id] = {};  // the viewer shows a preview: the part is sent again when the edit ends
  }

  core::Camera camera() const override { return camera_ ? *camera_ : session_->camera(); }

  void sync_view() override {
    if (!camera_ || session_->mode() == core::Mode::contour || *camera_ == session_->camera()) return;
    apply(core::op::ViewOp{camera_->view.rotation, camera_->projection, camera_->eye_distance});
  }

  void log(LogLevel level, const std::string& text) override { log_(level, text); }

  // Routing: the tools in core::Mode's order, and the one of the mode.
  static_assert(static_cast<int>(core::Mode::contour) == 0 && static_cast<int>(core::Mode::curves) == 2);
  std::array<ModeTool*, 3> tools() { return {&contour_, &blobs_, &curves_}; }
  ModeTool& tool() { return *tools().at(static_cast<std::size_t>(session_->mode())); }

  /// The overlay viewers see: curves mode's own, else the contour surfaces' (handles show in blobs
  /// mode too).
  ModeTool& overlay_tool() { return session_->mode() == core::Mode::curves ? static_cast<ModeTool&>(curves_) : contour_; }

  void handle(const Gesture& g) {
    // Only before what reads the view: an undo must take back the user's last operation, not a view.
    if (std::holds_alternative<gesture::Draw>(g) || std::holds_alternative<gesture::Erase>(g) ||
        std::holds_alternative<gesture::Drag>(g))
      sync_view();
    if (std::holds_alternative<gesture::Undo>(g))
      apply(core::op::Undo{});
    else if (std::holds_alternative<gesture::Redo>(g))
      apply(core::op::Redo{});
    else if (std::holds_alternative<gesture::NextMode>(g))
      switch_mode(next_mode(session_->mode()));
    else if (std::holds_alternative<gesture::NextAlternative>(g))
      contour_.choose_alternative("next");
    else if (std::holds_alternative<gesture::DragCancelled>(g) && contour_.dragging())
      contour_.end_drag(false);  // a handle's drag, whichever mode it began in
    else if (std::holds_alternative<gesture::DragCancelled>(g))
      curves_.gesture(g);
    else
      tool().gesture(g);
  }

  void handle_requests() {
    for (const protocol::ViewerRequest& r : server_->take_requests()) {
      if (const auto* c = std::get_if<protocol::Command>(&r))
        handle_command(*c);
      else if (const auto* v = std::get_if<protocol::ViewCamera>(&r))
        viewer_camera(*v);
      else
        contour_.viewer_drag(std::get<protocol::HandleDrag>(r));
    }
  }

  void handle_command(const protocol::Command& c) {
    using K = protocol::Command::Kind;
    if (c.kind == K::undo || c.kind == K::redo) {
      c.kind == K::undo ? apply(core::op::Undo{}) : apply(core::op::Redo{});
    } else if (c.kind == K::export_scene) {
      export_scene(c.argument);
    } else if (c.kind == K::complete) {
      tool().complete_command();
    } else if (c.kind == K::mode) {
      const std::optional<core::Mode> m = c.argument == "next" ? next_mode(session_->mode()) : core::parse_mode(c.argument);
      if (m)
        switch_mode(*m);
      else
        status("no mode \"" + c.argument + "\" (blobs, contour, curves)");
    } else {
      contour_.choose_alternative(c.argument);
    }
  }

  /// The viewer's camera (protocol version 4): the view the next pen stroke is drawn in. It enters
  /// the session (a `view` operation) with the first stroke drawn in it, so an orbit alone adds
  /// nothing to undo; curves mode's overlay follows it at once (the epipolar lines, seed §5.1.1).
  void viewer_camera(const protocol::ViewCamera& c) {
    if (auto camera = camera_from_frame(c, session_->camera()))
      camera_ = *camera;
    else
      status("camera ignored: its rotation is not a rotation");
  }

  void switch_mode(core::Mode m) {
    if (session_->mode() != m) apply(core::op::ModeOp{m});
  }

  /// The changed parts, scene_end and status to the viewers. Once the input has ended every
  /// scene_end says so (a viewer's later command changes the scene, not that).
  void publish_changes(bool input_ended) {
    input_over_ = input_over_ || input_ended;
    input_ended = input_over_;
    if (!contour_.dragging()) overlay_tool().publish_overlay();
    const SceneChanges ch = scene_changes(session_->scene(), published_);
    for (core::PartId id : ch.removed) server_->publish_remove(id);
    for (core::PartId id : ch.changed)
      server_->publish_mesh(mesh_frame(session_->scene(), id), part_info(session_->scene(), id));
    server_->publish(protocol::SceneEnd{static_cast<std::uint32_t>(session_->scene().size()), input_ended});
    const std::size_t parts = session_->scene().size(), drawn = session_->contour_strokes().size();
    status((said_.empty() ? "" : said_ + "; ") + core::counted(parts, "part") +
           (drawn > 0 ? "; " + core::counted(drawn, "contour") + " drawn" : "") + tool().status_suffix() +
           (input_ended ? "; input ended" : ""));
    said_.clear();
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

  /// Kiosks: after idle_reset_s without the pen, the session is archived and the scene cleared.
  void reset_if_idle() {
    if (!kiosk_.due(session_->log().size(), Clock::now() - pen_->last_pen())) return;
    const std::optional<KioskArchive> archive = kiosk_.make_room();
    if (archive) export_scene({}, archive->session, {archive->scene}, true);
    session_ = std::make_unique<core::Session>(session_options_);
    for (ModeTool* t : tools()) t->reset();
    publish_changes(false);
    log_(LogLevel::info, kiosk_.log_line(archive));
    status(KioskReset::status_line(archive));
    export_scene();
  }

  /// Between work: the drawing completed once the pen has been away, and the kiosk's reset.
  void tick() {
    if (contour_.complete_if_pen_away(Clock::now() - pen_->last_pen(), o_.complete_after_s)) {
      publish_changes(false);
      export_scene();
    }
    reset_if_idle();
  }

  void model_loop() {
    std::optional<Work> w;
    while (queue_.pop(w, stop_, tick_)) {
      if (!w) {
        tick();
        continue;
      }
      const std::size_t before = session_->log().size();
      handle_requests();
      if (w->kind == Work::Kind::gesture) handle(w->gesture);
      const bool ended = w->kind == Work::Kind::input_ended;
      if (contour_.dragging() && (ended || session_->log().size() != before))
        contour_.end_drag(false);       // the scene changed under it
      if (contour_.dragging()) continue;  // viewers see the drag's previews; the session and its files are unchanged
      if (ended) contour_.complete_drawing();  // the input is over: so is the drawing
      publish_changes(ended);
      if (ended || session_->log().size() != before) export_scene();  // an orbit alone writes nothing
      if (ended && o_.once) {
        writer_.flush();  // a --once run is finished when its files are
        finished_ = true;
        return;
      }
    }
  }

  DaemonOptions o_;
  LogSink log_;
  std::unique_ptr<core::Session> session_;
  core::SessionOptions session_options_;
  std::chrono::milliseconds tick_{60'000};
  std::unique_ptr<MeshServer> server_;
  std::unique_ptr<PenInput> pen_;
  std::map<core::PartId, PublishedPart> published_;
  WorkQueue queue_;
  SceneWriter writer_;
  KioskReset kiosk_;
  BlobTool blobs_{*this};
  ContourTool contour_{*this};
  CurveTool curves_{*this};
  std::optional<core::Camera> camera_;  // the viewer's, since it last orbited
  std::string said_;                    // what the operations of the work in hand had to say, for the status line
  bool input_over_ = false;             // the input has ended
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
