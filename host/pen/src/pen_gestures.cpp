#include "inkshape/host/pen/pen_gestures.h"

#include <cmath>
#include <utility>

namespace inkshape::host {

std::optional<ButtonAction> parse_button_action(const std::string& s) {
  if (s == "none") return ButtonAction::none;
  if (s == "drag") return ButtonAction::drag;
  if (s == "undo") return ButtonAction::undo;
  if (s == "redo") return ButtonAction::redo;
  if (s == "next_mode") return ButtonAction::next_mode;
  if (s == "complete") return ButtonAction::complete;
  if (s == "next_alternative") return ButtonAction::next_alternative;
  return std::nullopt;
}

void GestureMapper::feed(const StrokeEvent& e, std::vector<Gesture>& out) {
  using T = StrokeEvent::Type;
  switch (e.type) {
    case T::button_pressed:
    case T::button_released: {
      const bool down = e.type == T::button_pressed;
      (e.button == PenButton::barrel ? barrel_down_ : secondary_down_) = down;
      if (!down) break;
      // Click actions fire on press.
      switch (action_of(e.button)) {
        case ButtonAction::undo: out.push_back(gesture::Undo{}); break;
        case ButtonAction::redo: out.push_back(gesture::Redo{}); break;
        case ButtonAction::next_mode: out.push_back(gesture::NextMode{}); break;
        case ButtonAction::complete: out.push_back(gesture::Complete{}); break;
        case ButtonAction::next_alternative: out.push_back(gesture::NextAlternative{}); break;
        case ButtonAction::drag:
        case ButtonAction::none: break;
      }
      break;
    }
    case T::began:
      x0_ = e.point.x;
      y0_ = e.point.y;
      stroke_drags_ = dragging() && e.tool != core::Tool::eraser;
      break;
    case T::moved:
      // A stroke is a drag once the drag button is held during it, until the tip lifts.
      stroke_drags_ = stroke_drags_ || (dragging() && e.tool != core::Tool::eraser);
      if (stroke_drags_) out.push_back(gesture::DragMove{x0_, y0_, e.point.x, e.point.y});
      break;
    case T::cancelled:
      if (stroke_drags_) out.push_back(gesture::DragCancelled{});
      stroke_drags_ = false;
      break;
    case T::ended: {
      const bool drag = std::exchange(stroke_drags_, false) || dragging();
      const auto& pts = e.stroke.points;
      if (pts.empty()) break;
      if (e.stroke.tool == core::Tool::eraser) {
        out.push_back(gesture::Erase{pts.front().x, pts.front().y});
        break;
      }
      if (drag) {
        out.push_back(gesture::Drag{pts.front().x, pts.front().y, pts.back().x, pts.back().y});
        break;
      }
      double length = 0;
      for (std::size_t i = 1; i < pts.size(); ++i)
        length += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
      if (length < config_.min_stroke_px)
        out.push_back(gesture::Tap{pts.front().x, pts.front().y});
      else
        out.push_back(gesture::Draw{e.stroke});
      break;
    }
    default: break;
  }
}

}  // namespace inkshape::host
