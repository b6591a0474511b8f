#include "inkshape/host/daemon/curve_tool.h"

#include "inkshape/core/scene/picking.h"
#include "inkshape/host/daemon/curve_overlay.h"

namespace inkshape::host {

void CurveTool::gesture(const Gesture& g) {
  if (const auto* d = std::get_if<gesture::Draw>(&g)) {
    draw(d->stroke);
  } else if (const auto* t = std::get_if<gesture::Tap>(&g)) {
    pick_section_point({t->x, t->y});
  } else if (const auto* m = std::get_if<gesture::DragMove>(&g)) {
    preview_drag({m->x0, m->y0}, {m->x, m->y});
  } else if (const auto* drag = std::get_if<gesture::Drag>(&g)) {
    if (!drag_curve({drag->x0, drag->y0}, {drag->x1, drag->y1})) translate(*drag);
  } else if (std::holds_alternative<gesture::DragCancelled>(g)) {
    end_drag();
  } else {
    ModeTool::gesture(g);
  }
}

NextCurveStroke CurveTool::next_curve() const {
  return next_curve_stroke(session().scene(), session().selected(), context().camera(), section_at_);
}

std::string CurveTool::status_suffix() const { return "; " + describe(next_curve()); }

std::optional<CurvePoint> CurveTool::curve_at(const Eigen::Vector2d& at) const {
  return curve_point_at(session().scene(), session().selected(), context().camera(), at);
}

/// The tip stroke (seed §5.1.2-5.1.3): a backbone, a redraw after the view turned, or a
/// cross-section after a tap picked its point.
void CurveTool::draw(const core::Stroke& stroke) {
  const NextCurveStroke next = next_curve();
  if (next.kind == NextCurveStroke::Kind::cross_section) section_at_.reset();  // one stroke per tap
  context().apply(curve_stroke_operation(next, stroke));
}

/// A tap on a curve picks the point a section is drawn at (its plane shows in the overlay, seed
/// §5.1.2); elsewhere it selects what is there (nothing: the next stroke is a new curve).
void CurveTool::pick_section_point(const Eigen::Vector2d& at) {
  section_at_ = curve_at(at);
  const core::PartId id =
      section_at_ ? section_at_->part : core::part_at(session().scene(), context().camera().view, at.x(), at.y());
  if (id != session().selected()) context().apply(core::op::Select{id});
  if (section_at_) context().say("turn the view to face the square, then draw the section");
}

/// A barrel drag that began on a curve: an interior point shears it, an end point moves (seed
/// §5.1.2). False when it began off every curve.
bool CurveTool::drag_curve(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const std::optional<CurvePoint> p = drag_ ? drag_->point : curve_at(from);
  end_drag();
  if (!p) return false;
  context().apply(curve_drag_operation(session(), *p, to));
  return true;
}

/// The curve as the drag that began at `from` leaves it with the pen at `to`, in the overlay; a
/// position the edit refuses says why. The session changes when the tip lifts.
void CurveTool::preview_drag(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  if (!drag_) drag_ = Drag{curve_at(from)};
  if (!drag_->point) return;  // begun off the curves: a part's drag
  const CurvePoint p = *drag_->point;
  try {
    const std::vector<Eigen::Vector3d> moved = dragged_curve(session().scene(), p, context().camera(), to);
    overlay_ = curve_overlay(session().scene(), p.part, context().camera(), section_at_, &moved);
    context().publish_overlay(*overlay_, *this);
  } catch (const std::exception& e) {
    context().say(std::string("cannot move the curve so: ") + e.what());
  }
}

void CurveTool::end_drag() {
  if (drag_ && drag_->point) overlay_.reset();  // the preview goes
  drag_.reset();
}

void CurveTool::publish_overlay() {
  if (drag_ && drag_->point) return;  // its preview shows
  protocol::Overlay ov = curve_overlay(session().scene(), session().selected(), context().camera(), section_at_);
  if (overlay_ == ov) return;
  overlay_ = ov;
  context().publish_overlay(std::move(ov), *this);
}

void CurveTool::reset() {
  section_at_.reset();
  drag_.reset();
}

}  // namespace inkshape::host
