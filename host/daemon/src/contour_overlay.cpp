#include "inkshape/host/daemon/contour_overlay.h"

#include <algorithm>

#include "inkshape/core/contour/control_points.h"

namespace inkshape::host {

namespace {

void add_hidden_contours(const core::LabeledDrawing& d, protocol::Overlay& ov) {
  for (const core::DrawingEdge& e : d.edges) {
    if (!e.hidden) continue;
    protocol::Overlay::Curve c{static_cast<std::uint8_t>(std::min(e.label, 2)), {}};
    for (const auto& p : e.points) c.points.push_back({static_cast<float>(p.x()), static_cast<float>(p.y())});
    ov.curves.push_back(std::move(c));
  }
  for (const core::DrawingVertex& v : d.vertices) {
    if (v.kind != core::VertexKind::hidden_cusp) continue;
    const float x = static_cast<float>(v.position.x()), y = static_cast<float>(v.position.y()), r = 5;
    ov.curves.push_back({overlay_label::hidden_cusp, {{x + r, y}, {x, y + r}, {x - r, y}, {x, y - r}, {x + r, y}}});
  }
}

}  // namespace

protocol::Overlay drawing_overlay(const std::vector<core::Stroke>& drawn, const core::LabeledDrawing* completed) {
  protocol::Overlay ov;
  for (const core::Stroke& st : drawn) {
    protocol::Overlay::Curve c{overlay_label::drawn, {}};
    for (const auto& p : st.points) c.points.push_back({static_cast<float>(p.x), static_cast<float>(p.y)});
    ov.curves.push_back(std::move(c));
  }
  if (completed) add_hidden_contours(*completed, ov);
  return ov;
}

// seed §3.8.
protocol::Overlay handles_overlay(const core::CompletionConfiguration& configuration) {
  protocol::Overlay ov;
  add_hidden_contours(configuration.drawing, ov);
  const auto r = static_cast<float>(kHandleRadius);
  for (const core::ControlPointMove& h : core::movable_control_points(configuration)) {
    const float x = static_cast<float>(h.position.x()), y = static_cast<float>(h.position.y());
    ov.curves.push_back(
        {overlay_label::handle, {{x - r, y - r}, {x + r, y - r}, {x + r, y + r}, {x - r, y + r}, {x - r, y - r}}});
  }
  return ov;
}

}  // namespace inkshape::host
