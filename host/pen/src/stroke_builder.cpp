#include "inkshape/host/pen/stroke_builder.h"

#include <utility>

namespace inkshape::host {

void StrokeBuilder::finish(StrokeEvent::Type type, std::vector<StrokeEvent>& out) {
  StrokeEvent e;
  e.type = type;
  e.tool = stroke_.tool;
  if (!stroke_.points.empty()) e.point = stroke_.points.back();
  e.stroke = std::move(stroke_);
  stroke_ = {};
  in_stroke_ = false;
  out.push_back(std::move(e));
}

void StrokeBuilder::leave_proximity(const core::StrokePoint& p, std::vector<StrokeEvent>& out) {
  if (in_stroke_) finish(StrokeEvent::Type::cancelled, out);
  // Buttons held as the pen leaves are released first, as libinput does on proximity out: what
  // listens never sees a button that stays down while no pen is there.
  for (auto [held, b] : {std::pair{&barrel_, PenButton::barrel}, std::pair{&secondary_, PenButton::secondary_barrel}}) {
    if (!*held) continue;
    *held = false;
    StrokeEvent e;
    e.type = StrokeEvent::Type::button_released;
    e.point = p;
    e.tool = tool_;
    e.button = b;
    out.push_back(e);
  }
  if (in_range_) {
    StrokeEvent e;
    e.type = StrokeEvent::Type::proximity_out;
    e.point = p;
    e.tool = tool_;
    out.push_back(e);
  }
  in_range_ = false;
}

void StrokeBuilder::feed(const PenSample& s, std::vector<StrokeEvent>& out) {
  const core::StrokePoint p{s.x, s.y, s.pressure, s.t};
  if (!s.in_range) {
    leave_proximity(p, out);
    return;
  }
  if (!in_range_) {
    in_range_ = true;
    tool_ = s.tool;
    StrokeEvent e;
    e.type = StrokeEvent::Type::proximity_in;
    e.point = p;
    e.tool = tool_;
    out.push_back(e);
  } else if (s.tool != tool_) {
    if (in_stroke_) finish(StrokeEvent::Type::ended, out);
    tool_ = s.tool;
    StrokeEvent e;
    e.type = StrokeEvent::Type::tool_changed;
    e.point = p;
    e.tool = tool_;
    out.push_back(e);
  }
  auto button = [&](bool now, bool& was, PenButton b) {
    if (now == was) return;
    was = now;
    StrokeEvent e;
    e.type = now ? StrokeEvent::Type::button_pressed : StrokeEvent::Type::button_released;
    e.point = p;
    e.tool = tool_;
    e.button = b;
    out.push_back(e);
  };
  button(s.barrel, barrel_, PenButton::barrel);
  button(s.secondary_barrel, secondary_, PenButton::secondary_barrel);

  if (s.contact && !in_stroke_) {
    in_stroke_ = true;
    stroke_ = {};
    stroke_.tool = tool_;
    stroke_.has_pressure = true;
    stroke_.has_time = true;
    stroke_.points.push_back(p);
    StrokeEvent e;
    e.type = StrokeEvent::Type::began;
    e.point = p;
    e.tool = tool_;
    out.push_back(e);
  } else if (s.contact) {
    stroke_.points.push_back(p);
    StrokeEvent e;
    e.type = StrokeEvent::Type::moved;
    e.point = p;
    e.tool = tool_;
    out.push_back(e);
  } else if (in_stroke_) {
    finish(StrokeEvent::Type::ended, out);
  }
}

void StrokeBuilder::device_lost(std::vector<StrokeEvent>& out) {
  leave_proximity(stroke_.points.empty() ? core::StrokePoint{} : stroke_.points.back(), out);
}

}  // namespace inkshape::host
