#include "inkshape/host/daemon/contour_tool.h"

#include <cstdio>

#include "inkshape/core/contour/control_points.h"
#include "inkshape/core/sketch/errors.h"
#include "inkshape/host/daemon/contour_overlay.h"

namespace inkshape::host {

void ContourTool::gesture(const Gesture& g) {
  if (const auto* d = std::get_if<gesture::Draw>(&g)) {
    if (const auto r = context().apply(core::op::ContourStroke{d->stroke})) {
      drawing_completion_ = r->completion;
      drawing_of_ = session().contour_strokes();
    }
  } else if (const auto* m = std::get_if<gesture::DragMove>(&g)) {
    drag_handle({m->x0, m->y0}, {m->x, m->y}, DragPhase::moving);  // the barrel held on a handle
  } else if (const auto* drag = std::get_if<gesture::Drag>(&g)) {
    if (!drag_handle({drag->x0, drag->y0}, {drag->x1, drag->y1}, DragPhase::released)) translate(*drag);
  } else if (std::holds_alternative<gesture::Complete>(g)) {
    complete_drawing();
  } else {
    ModeTool::gesture(g);
  }
}

void ContourTool::complete_command() {
  completion_tried_ = static_cast<std::size_t>(-1);  // asked for: try again even if it failed before
  if (session().contour_strokes().empty()) context().status("nothing to complete: draw contours first");
  complete_drawing();
}

void ContourTool::complete_drawing() {
  if (session().mode() != core::Mode::contour || session().contour_strokes().empty()) return;
  if (completion_tried_ == session().log().size()) return;
  completion_tried_ = session().log().size();
  context().apply(core::op::Complete{});
}

bool ContourTool::complete_if_pen_away(std::chrono::duration<double> away, double after_s) {
  if (after_s <= 0 || session().mode() != core::Mode::contour) return false;
  if (away < std::chrono::duration<double>(after_s)) return false;
  const std::size_t before = session().log().size();
  complete_drawing();
  return session().log().size() != before;
}

void ContourTool::choose_alternative(const std::string& argument) {
  const core::PartId id = session().selected();
  const core::ContourPayload* c =
      id != core::kNoPart && session().scene().contains(id) ? session().scene().part(id).contour() : nullptr;
  if (!c) return context().status("select a contour surface to choose its alternative");
  int k = 0;
  if (argument == "next" || argument.empty())
    k = c->alternative + 1;
  else if (std::sscanf(argument.c_str(), "%d", &k) == 1)
    k -= 1;
  if (!context().apply(core::op::ChooseAlternative{id, k}) && argument == "next")
    context().apply(core::op::ChooseAlternative{id, 0});
}

/// The selected contour surface when it sits where it was built, so that its drawing lies under
/// it: the surface whose hidden contours and handles the overlay shows (seed §3.8).
const core::ContourPayload* ContourTool::edited_surface() const {
  const core::PartId id = session().selected();
  if (id == core::kNoPart || !session().scene().contains(id)) return nullptr;
  const core::ContourPayload* surface = session().scene().part(id).contour();
  if (!surface ||
      !session().scene().world_transform(id).isApprox(Eigen::Isometry3d(Eigen::Translation3d(surface->built_at))))
    return nullptr;  // moved or turned: its drawing no longer lies under it
  return surface;
}

/// The drawing in progress with its best completion (docs/protocol.md, overlay), or, with none in
/// progress, the edited surface's hidden contours and handles. Sent on change; a handle drag sends
/// its own as it goes.
void ContourTool::publish_overlay() {
  if (drag_) return;
  const std::vector<core::Stroke>& drawn = session().contour_strokes();
  const core::ContourPayload* surface = drawn.empty() ? edited_surface() : nullptr;
  const void* shape = surface ? session().scene().part(session().selected()).shape.get() : nullptr;
  if (!overlay_stale_ && drawn == overlay_of_ && shape == overlay_shape_) return;
  overlay_stale_ = false;
  overlay_of_ = drawn;
  overlay_shape_ = shape;
  protocol::Overlay ov = drawing_overlay(drawn, nullptr);
  try {
    if (!drawn.empty()) {
      ov = drawing_in_progress_overlay(drawn);
    } else if (surface) {
      core::FiguralCompletion f = completed(surface->strokes);
      core::apply_control_point_moves(f, surface->alternative, surface->moves);
      ov = handles_overlay(f.configurations.at(static_cast<std::size_t>(surface->alternative)));
    }
  } catch (const std::exception&) {
    // Not completable yet: the status line has said why; only the visible contours show.
  }
  context().publish_overlay(std::move(ov), *this);
}

/// Where the cleanup closed, joined or snapped strokes, the overlay shows them so, with the
/// completion the last contour stroke made when it is of this drawing (else completed here).
protocol::Overlay ContourTool::drawing_in_progress_overlay(const std::vector<core::Stroke>& drawn) const {
  std::shared_ptr<const core::FiguralCompletion> f = drawing_completion_;
  if (drawing_of_ != drawn) {
    try {
      f = std::make_shared<const core::FiguralCompletion>(completed(drawn));
    } catch (const core::UncompletableDrawing&) {
      f.reset();
    }
  }
  return f ? drawing_overlay(f->cleanup.changed() ? f->cleanup.sketch.strokes : drawn,
                             &f->configurations.front().drawing)
           : drawing_overlay(cleaned(drawn), nullptr);
}

/// The drawing as the cleanup leaves it, or as drawn when the cleanup changed nothing.
std::vector<core::Stroke> ContourTool::cleaned(const std::vector<core::Stroke>& strokes) const {
  const core::Sketch sketch{session().options().canvas, core::Mode::contour, strokes};
  const core::StrokeCleanup c = core::clean_contour_strokes(sketch, session().options().contour.completion.cleanup);
  return c.changed() ? c.sketch.strokes : strokes;
}

core::FiguralCompletion ContourTool::completed(const std::vector<core::Stroke>& strokes) const {
  const core::Sketch sketch{session().options().canvas, core::Mode::contour, strokes};
  return core::complete_figure(sketch, session().options().contour.completion);
}

bool ContourTool::drag_handle(const Eigen::Vector2d& from, const Eigen::Vector2d& to, DragPhase phase) {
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

void ContourTool::viewer_drag(const protocol::HandleDrag& d) {
  using S = protocol::HandleDrag::State;
  const DragPhase phase = d.state == S::moving     ? DragPhase::moving
                          : d.state == S::released ? DragPhase::released
                                                   : DragPhase::cancelled;
  if (!drag_handle({d.x0, d.y0}, {d.x, d.y}, phase) && !drag_ && phase == DragPhase::released)
    context().status("no handle of the selected contour surface at (" + std::to_string(static_cast<int>(d.x0)) + ", " +
                     std::to_string(static_cast<int>(d.y0)) + ")");
}

bool ContourTool::begin_drag(const Eigen::Vector2d& at) {
  if (no_handle_at_ == at) return false;  // this drag was tried and is not a handle's
  no_handle_at_ = at;
  if (!session().contour_strokes().empty() || !edited_surface()) return false;
  const core::ContourModelling m{session().options().canvas, session().options().contour};
  try {
    // The square's corner is sqrt(2) radii away: a press anywhere on the square takes it.
    drag_ = core::ControlPointDrag::begin(session().scene(), session().selected(), at, m, 1.5 * kHandleRadius);
  } catch (const std::exception& e) {
    context().status(std::string("cannot drag: ") + e.what());
  }
  if (!drag_) return false;
  drag_tried_ = drag_->point().position;
  context().log(LogLevel::debug, "dragging " + core::describe(drag_->point()));
  return true;
}

/// The surface with the dragged point at `to`, to the viewers as a preview of the part (the session
/// changes when the drag ends); a position that breaks a rule says which and snaps back.
void ContourTool::preview_drag(const Eigen::Vector2d& to) {
  drag_tried_ = to;
  try {
    context().publish_preview(drag_->part(), drag_->move_to(to));
    context().status(core::describe(drag_->point()) + " follows");
  } catch (const std::exception& e) {
    context().log(LogLevel::info, std::string("drag snapped back: ") + e.what());
    context().say(std::string("snapped back: ") + e.what());
  }
  context().publish_overlay(handles_overlay(drag_->configuration()), *this);
}

void ContourTool::end_drag(bool commit) {
  const std::optional<core::op::MoveControlPoint> done = commit ? drag_->finish() : std::nullopt;
  drag_.reset();
  no_handle_at_.reset();
  overlay_stale_ = true;
  if (done) context().apply(*done);
}

}  // namespace inkshape::host
