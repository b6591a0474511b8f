#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "inkshape/core/sketch/stroke.h"
#include "inkshape/host/pen/stroke_builder.h"

namespace inkshape::host {

/// What a pen action means to the modeller (README "Pen gestures").
namespace gesture {
struct Draw {
  core::Stroke stroke;
};  // the tip drew a stroke
struct Erase {
  double x = 0, y = 0;
};  // the eraser end touched here
struct Drag {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};  // tip stroke with the drag button held, when the tip lifts
struct DragMove {
  double x0 = 0, y0 = 0, x = 0, y = 0;
};                        // ... and while it moves: it began at (x0, y0) and is at (x, y) now
struct DragCancelled {};  // ... or the pen left or was lost before the tip lifted
struct Tap {
  double x = 0, y = 0;
};  // a tip stroke too short to draw (curves mode: picks a curve point for a section, seed §5.1.2)
struct Undo {};
struct Redo {};
struct NextMode {};
struct Complete {};         // contour mode: build the drawing in progress (seed §3.5-3.7)
struct NextAlternative {};  // contour mode: the selected surface from its next completion (seed §3.8)
}  // namespace gesture
using Gesture =
    std::variant<gesture::Draw, gesture::Erase, gesture::Drag, gesture::DragMove, gesture::DragCancelled, gesture::Tap,
                 gesture::Undo, gesture::Redo, gesture::NextMode, gesture::Complete, gesture::NextAlternative>;

enum class ButtonAction { none, drag, undo, redo, next_mode, complete, next_alternative };

/// Which button does what (configurable in the kiosk config file).
struct GestureConfig {
  ButtonAction barrel = ButtonAction::drag;            // held while drawing: drag the part under the pen
  ButtonAction secondary_barrel = ButtonAction::undo;  // clicked while hovering
  /// A tip stroke shorter than this (canvas px, whole path) is a tap, not a drawing.
  double min_stroke_px = 6.0;
};

/// Parses "none|drag|undo|redo|next_mode|complete|next_alternative".
std::optional<ButtonAction> parse_button_action(const std::string& s);

/// A pure state machine from stroke events to gestures: tip strokes draw (or tap, when short), the eraser end erases
/// what its stroke starts on, a tip stroke with a "drag" button held drags, a click of an
/// undo/redo/next_mode/complete/next_alternative button hovering does that. A drag says where the tip is as it
/// moves (DragMove) and where it lifted (Drag). No clock, no I/O.
class GestureMapper {
 public:
  explicit GestureMapper(GestureConfig config = {}) : config_(config) {}
  void feed(const StrokeEvent& e, std::vector<Gesture>& out);

 private:
  ButtonAction action_of(PenButton b) const {
    return b == PenButton::barrel ? config_.barrel : config_.secondary_barrel;
  }
  bool dragging() const {
    return (barrel_down_ && config_.barrel == ButtonAction::drag) ||
           (secondary_down_ && config_.secondary_barrel == ButtonAction::drag);
  }
  GestureConfig config_;
  bool barrel_down_ = false, secondary_down_ = false;
  double x0_ = 0, y0_ = 0;     // where the tip went down
  bool stroke_drags_ = false;  // the drag button was held during the stroke in progress
};

}  // namespace inkshape::host
