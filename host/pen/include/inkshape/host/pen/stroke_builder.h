#pragma once

#include <vector>

#include "inkshape/core/sketch/stroke.h"
#include "inkshape/host/pen/normalizer.h"

namespace inkshape::host {

enum class PenButton { barrel, secondary_barrel };

struct StrokeEvent {
  enum class Type {
    proximity_in,  // tool is set
    proximity_out,
    began,           // point is the first point
    moved,           // point is the new point
    ended,           // stroke is the finished stroke
    cancelled,       // stroke holds what was drawn before proximity or the device was lost
    button_pressed,  // button is set
    button_released,
    tool_changed,  // tool is the new tool
  };
  Type type = Type::moved;
  core::StrokePoint point;
  core::Tool tool = core::Tool::pen;
  PenButton button = PenButton::barrel;
  core::Stroke stroke;  // only for ended and cancelled
};

/// A pure state machine from samples to stroke events: no clock, no I/O. A stroke begins on
/// contact, moves while in contact, ends on lift, and is cancelled when proximity or the device is
/// lost mid-stroke; button and tool changes are events of their own. Leaving proximity (or losing
/// the device) releases every held button with its own event before proximity_out, as libinput
/// does, so listeners need no reset of their own.
class StrokeBuilder {
 public:
  /// Feeds one sample; appends the events it causes to `out`.
  void feed(const PenSample& s, std::vector<StrokeEvent>& out);
  /// The device went away: a stroke in progress is cancelled, proximity ends.
  void device_lost(std::vector<StrokeEvent>& out);

  bool in_stroke() const { return in_stroke_; }
  const core::Stroke& current() const { return stroke_; }

 private:
  void finish(StrokeEvent::Type type, std::vector<StrokeEvent>& out);
  void leave_proximity(const core::StrokePoint& p, std::vector<StrokeEvent>& out);

  bool in_range_ = false;
  bool in_stroke_ = false;
  bool barrel_ = false, secondary_ = false;
  core::Tool tool_ = core::Tool::pen;
  core::Stroke stroke_;
};

}  // namespace inkshape::host
