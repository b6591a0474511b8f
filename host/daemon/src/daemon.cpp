#include "inkshape/host/daemon/daemon.h"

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

#include <Eigen/SVD>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/control_points.h"
#include "inkshape/core/io/scene_export.h"
#include "inkshape/core/io/session_json.h"
#include "inkshape/core/scene/control_point_drag.h"
#include "inkshape/core/scene/curve_operations.h"
#include "inkshape/core/scene/picking.h"
#include "inkshape/core/scene/session.h"
#include "inkshape/core/sketch/errors.h"
#include "inkshape/host/daemon/contour_overlay.h"
#include "inkshape/host/daemon/curve_overlay.h"
#include "inkshape/host/daemon/curve_pen.h"
#include "inkshape/host/daemon/mesh_server.h"
#include "inkshape/host/pen/pen_gestures.h"
#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/host/daemon/scene_frames.h"
#include "inkshape/host/daemon/scene_writer.h"
#include "inkshape/util/text_file.h"

namespace inkshape::host {

namespace {

// Work for the model thread.
struct Work {
  enum class Kind { gesture, command, input_ended } kind = Kind::gesture;
  Gesture gesture;
};

bool is_drag_move(const Work& w) {
  return w.kind == Work::Kind::gesture && std::holds_alternative<gesture::DragMove>(w.gesture);
}

class WorkQueue {
 public:
  /// Queues work; a drag's position replaces one still waiting, so the model thread gets the
  /// latest position and the pen path never waits for it (seed §3.8's live drag).
  void push(Work w) {
    {
      std::lock_guard lock(m_);
      if (is_drag_move(w) && !q_.empty() && is_drag_move(q_.back()))
        q_.back() = std::move(w);
      else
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
    session_options_.blobs.inflation.pressure_depth = o_.pressure_depth;
    session_ = std::make_unique<core::Session>(session_options_);
    GestureConfig gc;
    auto b = parse_button_action(o_.barrel), sb = parse_button_action(o_.secondary_barrel);
    if (!b || !sb)
      return make_error("button actions are none, drag, undo, redo, next_mode, complete or next_alternative");
    const std::optional<core::Mode> mode = core::parse_mode(o_.mode);
    if (!mode) return make_error("--mode is blobs, contour or curves");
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

  /// Shows `text` now and keeps it in the status line the work in hand ends with.
  void say(const std::string& text) {
    if (text.empty()) return;
    status(text);
    said_ = text;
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
    // An undo or redo may take the tapped curve point away, or change what it is.
    if (std::holds_alternative<core::op::Undo>(op) || std::holds_alternative<core::op::Redo>(op)) section_at_.reset();
    try {
      const core::OperationResult r = session_->apply(op);
      if (std::holds_alternative<core::op::ContourStroke>(op)) {
        drawing_completion_ = r.completion;
        drawing_of_ = session_->contour_strokes();
      }
      log_(LogLevel::info, r.operation + " (" + std::to_string(static_cast<int>(r.milliseconds)) + " ms)" +
                               (r.message.empty() ? "" : ": " + r.message));
      say(r.message);
      return true;
    } catch (const std::exception& e) {
      log_(LogLevel::warning, core::operation_name(op) + " ignored: " + e.what());
      say(core::operation_name(op) + " ignored: " + e.what());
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

  /// What the next_mode button and the viewer's `mode next` switch to: blobs, contour, curves, blobs.
  core::Mode next_mode() const {
    switch (session_->mode()) {
      case core::Mode::blobs: return core::Mode::contour;
      case core::Mode::contour: return core::Mode::curves;
      case core::Mode::curves: break;
    }
    return core::Mode::blobs;
  }

  void switch_mode(core::Mode m) {
    if (session_->mode() != m) apply(core::op::ModeOp{m});
  }

  void handle(const Gesture& g) {
    const core::Scene& scene = session_->scene();
    const core::Mode mode = session_->mode();
    // Only before what reads the view: an undo must take back the user's last operation, not a view.
    if (std::holds_alternative<gesture::Draw>(g) || std::holds_alternative<gesture::Erase>(g) ||
        std::holds_alternative<gesture::Drag>(g))
      sync_view();
    const core::View& view = session_->view();
    if (auto* d = std::get_if<gesture::Draw>(&g)) {
      if (mode == core::Mode::contour)
        apply(core::op::ContourStroke{d->stroke});
      else if (mode == core::Mode::curves)
        draw_curve_stroke(d->stroke);
      else
        apply(core::op::StrokeOp{d->stroke});
    } else if (auto* e = std::get_if<gesture::Erase>(&g)) {
      const core::PartId id = core::part_at(scene, view, e->x, e->y);
      if (id != core::kNoPart) apply(core::op::Delete{id});
    } else if (auto* t = std::get_if<gesture::Tap>(&g)) {
      if (mode == core::Mode::curves) pick_section_point({t->x, t->y});
    } else if (auto* m = std::get_if<gesture::DragMove>(&g)) {
      // Contour mode: the barrel held on a handle drags its control point (seed §3.8); curves mode:
      // on a curve, its edit shows as the pen moves (seed §5.1.2).
      if (mode == core::Mode::contour) drag_handle({m->x0, m->y0}, {m->x, m->y}, DragPhase::moving);
      if (mode == core::Mode::curves) preview_curve_drag({m->x0, m->y0}, {m->x, m->y});
    } else if (auto* drag = std::get_if<gesture::Drag>(&g)) {
      const bool handle = (mode == core::Mode::contour &&
                           drag_handle({drag->x0, drag->y0}, {drag->x1, drag->y1}, DragPhase::released)) ||
                          (mode == core::Mode::curves && drag_curve({drag->x0, drag->y0}, {drag->x1, drag->y1}));
      const core::PartId id = handle ? core::kNoPart : core::part_at(scene, view, drag->x0, drag->y0);
      if (id != core::kNoPart)
        apply(core::op::Translate{id, drag->x1 - drag->x0, drag->y1 - drag->y0, false, {drag->x0, drag->y0}});
    } else if (std::holds_alternative<gesture::Undo>(g))
      apply(core::op::Undo{});
    else if (std::holds_alternative<gesture::Redo>(g))
      apply(core::op::Redo{});
    else if (std::holds_alternative<gesture::NextMode>(g))
      switch_mode(next_mode());
    else if (std::holds_alternative<gesture::Complete>(g))
      mode == core::Mode::contour ? complete_drawing() : complete_part();
    else if (std::holds_alternative<gesture::NextAlternative>(g))
      choose_alternative("next");
    else if (std::holds_alternative<gesture::DragCancelled>(g) && drag_)
      end_drag(false);
    else if (std::holds_alternative<gesture::DragCancelled>(g))
      end_curve_drag();
  }

  void handle_requests() {
    for (const protocol::ViewerRequest& r : server_->take_requests()) {
      if (const auto* c = std::get_if<protocol::Command>(&r))
        handle_command(*c);
      else if (const auto* v = std::get_if<protocol::ViewCamera>(&r))
        viewer_camera(*v);
      else
        handle_drag(std::get<protocol::HandleDrag>(r));
    }
  }

  void handle_command(const protocol::Command& c) {
    using K = protocol::Command::Kind;
    if (c.kind == K::undo)
      apply(core::op::Undo{});
    else if (c.kind == K::redo)
      apply(core::op::Redo{});
    else if (c.kind == K::export_scene)
      export_scene(c.argument);
    else if (c.kind == K::complete) {
      completion_tried_ = static_cast<std::size_t>(-1);  // asked for: try again even if it failed before
      if (session_->mode() != core::Mode::contour)
        complete_part();
      else if (session_->contour_strokes().empty())
        status("nothing to complete: draw contours first");
      complete_drawing();
    } else if (c.kind == K::mode) {
      const std::optional<core::Mode> m = c.argument == "next" ? next_mode() : core::parse_mode(c.argument);
      if (m)
        switch_mode(*m);
      else
        status("no mode \"" + c.argument + "\" (blobs, contour, curves)");
    } else {
      choose_alternative(c.argument);
    }
  }

  /// The viewer's camera (protocol version 4): the view the next pen stroke is drawn in. It enters
  /// the session (a `view` operation) with the first stroke drawn in it, so an orbit alone adds
  /// nothing to undo; curves mode's overlay follows it at once (the epipolar lines, seed §5.1.1).
  void viewer_camera(const protocol::ViewCamera& c) {
    Eigen::Matrix3d r;
    for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = c.rotation[static_cast<std::size_t>(i)];
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d nearest = svd.matrixU() * svd.matrixV().transpose();  // floats to a rotation
    if (!((r - nearest).norm() < 1e-3) || nearest.determinant() < 0) {
      status("camera ignored: its rotation is not a rotation");
      return;
    }
    core::Camera camera = session_->camera();
    camera.view.rotation = nearest;
    camera.projection = c.projection == protocol::ViewCamera::Projection::perspective ? core::Projection::perspective
                                                                                      : core::Projection::orthographic;
    camera.eye_distance = c.eye_distance;
    camera_ = camera;
  }

  /// The camera the user sees: the viewer's, else the session's.
  core::Camera camera_now() const { return camera_ ? *camera_ : session_->camera(); }

  /// Puts the viewer's camera in the session before an operation that reads the view.
  void sync_view() {
    if (!camera_ || session_->mode() == core::Mode::contour || *camera_ == session_->camera()) return;
    apply(core::op::ViewOp{camera_->view.rotation, camera_->projection, camera_->eye_distance});
  }

  /// What the next tip stroke does in curves mode, in the view the user sees.
  NextCurveStroke next_curve() const {
    return next_curve_stroke(session_->scene(), session_->selected(), camera_now(), section_at_);
  }

  /// Curves mode's tip stroke (seed §5.1.2-5.1.3): a backbone, a redraw after the view turned, or
  /// a cross-section after a tap picked its point.
  void draw_curve_stroke(const core::Stroke& stroke) {
    const NextCurveStroke next = next_curve();
    if (next.kind == NextCurveStroke::Kind::cross_section) section_at_.reset();  // one stroke per tap
    apply(curve_stroke_operation(next, stroke));
  }

  /// Curves mode's tap: on a curve, picks the point a section is drawn at (its plane shows in the
  /// overlay, seed §5.1.2); elsewhere, selects what is there (nothing: the next stroke is a new curve).
  void pick_section_point(const Eigen::Vector2d& at) {
    section_at_ = curve_at(at);
    const core::PartId id =
        section_at_ ? section_at_->part : core::part_at(session_->scene(), camera_now().view, at.x(), at.y());
    if (id != session_->selected()) apply(core::op::Select{id});
    if (section_at_) say("turn the view to face the square, then draw the section");
  }

  /// Curves mode's barrel drag that began on a curve: an interior point shears it, an end point
  /// moves (seed §5.1.2). False when it began off every curve.
  bool drag_curve(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    const std::optional<CurvePoint> p = curve_drag_ ? curve_drag_->point : curve_at(from);
    end_curve_drag();
    if (!p) return false;
    apply(curve_drag_operation(*session_, *p, to));
    return true;
  }

  std::optional<CurvePoint> curve_at(const Eigen::Vector2d& at) const {
    return curve_point_at(session_->scene(), session_->selected(), camera_now(), at);
  }

  /// The curve as the barrel drag that began at `from` leaves it with the pen at `to`, in the
  /// overlay; a position the edit refuses says why. The session changes when the tip lifts.
  void preview_curve_drag(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    if (!curve_drag_) curve_drag_ = CurveDrag{curve_at(from)};
    if (!curve_drag_->point) return;  // begun off the curves: a part's drag
    const CurvePoint p = *curve_drag_->point;
    try {
      const std::vector<Eigen::Vector3d> moved = dragged_curve(session_->scene(), p, camera_now(), to);
      curve_overlay_ = curve_overlay(session_->scene(), p.part, camera_now(), section_at_, &moved);
      server_->publish(*curve_overlay_);
    } catch (const std::exception& e) {
      say(std::string("cannot move the curve so: ") + e.what());
    }
  }

  void end_curve_drag() {
    if (curve_drag_ && curve_drag_->point) curve_overlay_.reset();  // the preview goes
    curve_drag_.reset();
  }

  /// The complete button and command outside contour mode: the selected curve becomes a cylinder
  /// (seed §5.1.3), a selected blob merges with its parent (seed §4.4), one step per press.
  void complete_part() {
    sync_view();  // a merge attaches by what the view sees (seed §4.3.2)
    const core::PartId id = session_->selected();
    if (id == core::kNoPart || !session_->scene().contains(id)) return status("select a curve or a blob to complete");
    const core::Part& part = session_->scene().part(id);
    if (part.curve()) {
      section_at_.reset();
      apply(core::op::Cylinder{id});
    } else if (part.parent != core::kNoPart && !part.contour() && !session_->scene().part(part.parent).curve()) {
      apply(core::op::Merge{{part.parent, id}});
    } else {
      status("nothing to complete: part " + std::to_string(id) + " has no parent to merge with");
    }
  }

  /// The viewer's handle_drag (protocol version 3): its positions arrive coalesced.
  void handle_drag(const protocol::HandleDrag& d) {
    using S = protocol::HandleDrag::State;
    const DragPhase phase = d.state == S::moving     ? DragPhase::moving
                            : d.state == S::released ? DragPhase::released
                                                     : DragPhase::cancelled;
    if (!drag_handle({d.x0, d.y0}, {d.x, d.y}, phase) && !drag_ && phase == DragPhase::released)
      status("no handle of the selected contour surface at (" + std::to_string(static_cast<int>(d.x0)) + ", " +
             std::to_string(static_cast<int>(d.y0)) + ")");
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

  /// The selected contour surface when it sits where it was built, so that its drawing lies under
  /// it: the surface whose hidden contours and handles the overlay shows (seed §3.8).
  const core::ContourPayload* edited_surface() const {
    const core::PartId id = session_->selected();
    if (id == core::kNoPart || !session_->scene().contains(id)) return nullptr;
    const core::ContourPayload* surface = session_->scene().part(id).contour();
    if (!surface ||
        !session_->scene().world_transform(id).isApprox(Eigen::Isometry3d(Eigen::Translation3d(surface->built_at))))
      return nullptr;  // moved or turned: its drawing no longer lies under it
    return surface;
  }

  /// Contour mode's overlay (docs/protocol.md, overlay): the drawing in progress with its best
  /// completion, or, with none in progress, the edited surface's hidden contours and handles. Sent
  /// on change; a handle drag sends its own as it goes.
  void publish_overlay() {
    if (drag_) return;
    if (session_->mode() == core::Mode::curves) return publish_curve_overlay();
    const std::vector<core::Stroke>& drawn = session_->contour_strokes();
    const core::ContourPayload* surface = drawn.empty() ? edited_surface() : nullptr;
    const void* shape = surface ? session_->scene().part(session_->selected()).shape.get() : nullptr;
    if (!overlay_stale_ && drawn == overlay_of_ && shape == overlay_shape_) return;
    overlay_stale_ = false;
    curve_overlay_.reset();
    overlay_of_ = drawn;
    overlay_shape_ = shape;
    protocol::Overlay ov = drawing_overlay(drawn, nullptr);
    try {
      if (!drawn.empty()) {
        // Where the cleanup closed, joined or snapped strokes, the overlay shows them so.
        // The completion the last contour stroke made, when it is of this drawing (null: not
        // completable yet); else completed here.
        std::shared_ptr<const core::FiguralCompletion> f = drawing_completion_;
        if (drawing_of_ != drawn) {
          try {
            f = std::make_shared<const core::FiguralCompletion>(completed(drawn));
          } catch (const core::UncompletableDrawing&) {
            f.reset();
          }
        }
        ov = f ? drawing_overlay(f->cleanup.changed() ? f->cleanup.sketch.strokes : drawn,
                                 &f->configurations.front().drawing)
               : drawing_overlay(cleaned(drawn), nullptr);
      } else if (surface) {
        core::FiguralCompletion f = completed(surface->strokes);
        core::apply_control_point_moves(f, surface->alternative, surface->moves);
        ov = handles_overlay(f.configurations.at(static_cast<std::size_t>(surface->alternative)));
      }
    } catch (const std::exception&) {
      // Not completable yet: the status line has said why; only the visible contours show.
    }
    server_->publish(std::move(ov));
  }

  /// Curves mode's overlay (docs/protocol.md, overlay): the selected curve, its epipolar lines once
  /// the view turns, the square a section is drawn on; sent when it changes.
  void publish_curve_overlay() {
    if (curve_drag_ && curve_drag_->point) return;  // its preview shows
    protocol::Overlay ov = curve_overlay(session_->scene(), session_->selected(), camera_now(), section_at_);
    if (curve_overlay_ == ov) return;
    overlay_stale_ = true;  // contour mode sends its own again when it comes back
    curve_overlay_ = ov;
    server_->publish(std::move(ov));
  }

  /// The drawing as the cleanup leaves it, or as drawn when the cleanup changed nothing.
  std::vector<core::Stroke> cleaned(const std::vector<core::Stroke>& strokes) const {
    const core::Sketch sketch{session_->options().canvas, core::Mode::contour, strokes};
    const core::StrokeCleanup c = core::clean_contour_strokes(sketch, session_->options().contour.completion.cleanup);
    return c.changed() ? c.sketch.strokes : strokes;
  }

  core::FiguralCompletion completed(const std::vector<core::Stroke>& strokes) const {
    const core::Sketch sketch{session_->options().canvas, core::Mode::contour, strokes};
    return core::complete_figure(sketch, session_->options().contour.completion);
  }

  enum class DragPhase { moving, released, cancelled };

  /// A drag from the viewer or the pen that began at `from`: when it began on a handle of the
  /// edited surface, its control point follows to `to` (seed §3.8). Returns false when the drag is
  /// not a handle's.
  bool drag_handle(const Eigen::Vector2d& from, const Eigen::Vector2d& to, DragPhase phase) {
    if (!drag_ && !begin_drag(from)) {
      if (phase != DragPhase::moving) no_handle_at_.reset();  // that drag is over
      return false;
    }
    if (phase == DragPhase::cancelled) {
      end_drag(false);
      return true;
    }
    if (to != drag_tried_) preview_drag(to);
    if (phase == DragPhase::released) end_drag(true);
    return true;
  }

  bool begin_drag(const Eigen::Vector2d& at) {
    if (no_handle_at_ == at) return false;  // this drag was tried and is not a handle's
    no_handle_at_ = at;
    if (!session_->contour_strokes().empty() || !edited_surface()) return false;
    const core::ContourModelling m{session_->options().canvas, session_->options().contour};
    try {
      // The square's corner is sqrt(2) radii away: a press anywhere on the square takes it.
      drag_ = core::ControlPointDrag::begin(session_->scene(), session_->selected(), at, m, 1.5 * kHandleRadius);
    } catch (const std::exception& e) {
      status(std::string("cannot drag: ") + e.what());
    }
    if (!drag_) return false;
    drag_tried_ = drag_->point().position;
    log_(LogLevel::debug, "dragging " + core::describe(drag_->point()));
    return true;
  }

  /// The surface with the dragged point at `to`, to the viewers as a preview of the part (the
  /// session changes when the drag ends); a position that breaks a rule says which and snaps back.
  void preview_drag(const Eigen::Vector2d& to) {
    drag_tried_ = to;
    const core::PartId id = drag_->part();
    try {
      const core::Mesh mesh = drag_->move_to(to);
      server_->publish_mesh(mesh_frame(session_->scene(), id, mesh), part_info(session_->scene(), id));
      published_[id] = 0;  // the viewer shows a preview: the part is sent again when the drag ends
      status(core::describe(drag_->point()) + " follows");
    } catch (const std::exception& e) {
      log_(LogLevel::info, std::string("drag snapped back: ") + e.what());
      say(std::string("snapped back: ") + e.what());
    }
    server_->publish(handles_overlay(drag_->configuration()));
  }

  /// The drag ends: released, it becomes one MoveControlPoint of the session (one undo takes it
  /// back); cancelled, the part shows as it was.
  void end_drag(bool commit) {
    const std::optional<core::op::MoveControlPoint> done = commit ? drag_->finish() : std::nullopt;
    drag_.reset();
    no_handle_at_.reset();
    overlay_stale_ = true;
    if (done) apply(*done);
  }

  /// The changed parts, scene_end and status to the viewers. Once the input has ended every
  /// scene_end says so (a viewer's later command changes the scene, not that).
  void publish_changes(bool input_ended) {
    input_over_ = input_over_ || input_ended;
    input_ended = input_over_;
    publish_overlay();
    const SceneChanges ch = scene_changes(session_->scene(), published_);
    for (core::PartId id : ch.removed) server_->publish_remove(id);
    for (core::PartId id : ch.changed) server_->publish_mesh(mesh_frame(session_->scene(), id), part_info(session_->scene(), id));
    server_->publish(protocol::SceneEnd{static_cast<std::uint32_t>(session_->scene().size()), input_ended});
    const std::size_t drawn = session_->contour_strokes().size();
    const bool curves = session_->mode() == core::Mode::curves;
    status((said_.empty() ? "" : said_ + "; ") + std::to_string(session_->scene().size()) + " parts" +
           (drawn > 0 ? "; " + std::to_string(drawn) + " contours drawn" : "") +
           (curves ? "; " + describe(next_curve()) : "") + (input_ended ? "; input ended" : ""));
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
    section_at_.reset();
    curve_drag_.reset();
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
      const std::size_t before = session_->log().size();
      handle_requests();
      if (w->kind == Work::Kind::gesture) handle(w->gesture);
      const bool ended = w->kind == Work::Kind::input_ended;
      if (drag_ && (ended || session_->log().size() != before)) end_drag(false);  // the scene changed under it
      if (drag_) continue;            // viewers see the drag's previews; the session and its files are unchanged
      if (ended) complete_drawing();  // the input is over: so is the drawing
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
  std::shared_ptr<const core::FiguralCompletion> drawing_completion_;  // the last contour stroke's completion
  std::vector<core::Stroke> drawing_of_;                               // ... of this drawing
  const void* overlay_shape_ = nullptr;                          // ... and the contour surface whose handles it showed
  bool overlay_stale_ = false;                                   // a drag's overlay is showing: send the overlay again
  std::optional<core::ControlPointDrag> drag_;                   // a handle being dragged (seed §3.8)
  Eigen::Vector2d drag_tried_ = Eigen::Vector2d::Zero();         // ... the last position it was shown at
  std::optional<Eigen::Vector2d> no_handle_at_;                  // a drag that began here is not a handle's
  std::optional<core::Camera> camera_;                           // the viewer's, since it last orbited
  std::optional<CurvePoint> section_at_;                         // curves mode: a tap picked it for a section
  struct CurveDrag {
    std::optional<CurvePoint> point;  // the curve point it began on, if any
  };
  std::optional<CurveDrag> curve_drag_;             // curves mode: a barrel drag in progress
  std::optional<protocol::Overlay> curve_overlay_;  // curves mode: the overlay last sent
  std::string said_;         // what the operations of the work in hand had to say, for the status line
  bool input_over_ = false;  // the input has ended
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
