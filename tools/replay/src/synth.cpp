#include "inkshape/replay/synth.h"

#include <algorithm>
#include <cmath>

#include "inkshape/core/sketch/errors.h"
#include "inkshape/device_proto/firmware.h"
#include "inkshape/device_proto/report_descriptor.h"
#include "inkshape/host/canvas_mapping.h"

namespace inkshape::replay {
namespace dp = inkshape::device_proto;

double default_pressure(double u) {
  u = std::clamp(u, 0.0, 1.0);
  const double rise = std::min(1.0, u / 0.15), fall = std::min(1.0, (1 - u) / 0.15);
  return 0.3 + 0.35 * std::sin(1.5707963267948966 * std::min(rise, fall));
}

namespace {

struct TimedPoint {
  double x, y, pressure, t;
};

std::vector<TimedPoint> timed_points(const core::Stroke& s, double speed) {
  std::vector<TimedPoint> out;
  double len = 0;
  for (std::size_t i = 1; i < s.points.size(); ++i)
    len += std::hypot(s.points[i].x - s.points[i - 1].x, s.points[i].y - s.points[i - 1].y);
  double acc = 0, t = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const core::StrokePoint& p = s.points[i];
    if (i > 0) {
      const double d = std::hypot(p.x - s.points[i - 1].x, p.y - s.points[i - 1].y);
      acc += d;
      t = s.has_time ? p.t - s.points.front().t : t + d / speed;
      if (!out.empty() && t < out.back().t) t = out.back().t;
    }
    const double u = len > 0 ? acc / len : 0;
    out.push_back({p.x, p.y, s.has_pressure ? p.pressure : default_pressure(u), t});
  }
  return out;
}

}  // namespace

host::Recording synthesize_trace(const core::Sketch& sketch, const SynthOptions& options) {
  host::Recording rec;
  host::RecordedDevice dev;
  dev.name = dp::kProductName;
  dev.vendor_id = dp::kVendorId;
  dev.product_id = dp::kProductId;
  dev.has_ids = true;
  const auto desc = dp::report_descriptor();
  dev.descriptor.assign(desc.begin(), desc.end());
  rec.devices.push_back(dev);

  dp::FirmwareConfig fc;
  fc.report_rate_hz = options.rate_hz;
  dp::Firmware fw(fc);
  const double period = fw.sample_period_us() / 1e6;
  const double w_mm = static_cast<double>(dp::kLogicalMaxX) / dp::kUnitsPerMm;
  const double h_mm = static_cast<double>(dp::kLogicalMaxY) / dp::kUnitsPerMm;
  const host::CanvasMapping mapping({0, 0, w_mm, h_mm}, sketch.canvas);

  std::int64_t sample = 0;
  std::uint8_t buf[dp::kPenReportSize];
  auto emit = [&](const dp::PenState& pen) {
    std::size_t n = 0;
    if (fw.sample(pen, buf, &n) == dp::Status::ok && n > 0)
      rec.events.push_back({0, static_cast<std::int64_t>(std::llround(static_cast<double>(sample) * period * 1e6)),
                            std::vector<std::uint8_t>(buf, buf + n), 0});
    ++sample;
  };
  auto state_at = [&](double px, double py) {
    dp::PenState pen;
    double tx, ty;
    mapping.to_tablet(px, py, tx, ty);
    pen.x_mm = static_cast<float>(tx);
    pen.y_mm = static_cast<float>(ty);
    return pen;
  };
  const int settle = fc.debounce_samples + 1;  // samples a switch needs to be seen

  for (std::size_t si = 0; si < sketch.strokes.size(); ++si) {
    const core::Stroke& stroke = sketch.strokes[si];
    if (stroke.points.empty()) throw core::InvalidInput("strokes[" + std::to_string(si) + "] has no points");
    const std::vector<TimedPoint> pts = timed_points(stroke, options.speed_px_per_s);
    const bool eraser = stroke.tool == core::Tool::eraser;
    // Hover: descend from 15 mm to the surface above the first point.
    const int approach = std::max(settle + 1, static_cast<int>(options.approach_s / period));
    for (int i = 0; i < approach; ++i) {
      dp::PenState pen = state_at(pts.front().x, pts.front().y);
      pen.height_mm = static_cast<float>(15.0 * (1.0 - static_cast<double>(i + 1) / approach) + 0.5);
      pen.eraser_end = eraser;
      emit(pen);
    }
    // Contact, held until the debounced tip switch is down.
    for (int i = 0; i < settle; ++i) {
      dp::PenState pen = state_at(pts.front().x, pts.front().y);
      pen.height_mm = 0;
      pen.pressure = static_cast<float>(pts.front().pressure);
      pen.eraser_end = eraser;
      emit(pen);
    }
    // Along the path, sampled at the firmware's rate.
    const double duration = pts.back().t;
    std::size_t seg = 0;
    for (double t = period; t < duration; t += period) {
      while (seg + 1 < pts.size() && pts[seg + 1].t < t) ++seg;
      const TimedPoint& a = pts[seg];
      const TimedPoint& b = pts[std::min(seg + 1, pts.size() - 1)];
      const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0;
      dp::PenState pen = state_at(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y));
      pen.height_mm = 0;
      pen.pressure = static_cast<float>(a.pressure + f * (b.pressure - a.pressure));
      pen.eraser_end = eraser;
      emit(pen);
    }
    for (int i = 0; i < settle; ++i) {
      dp::PenState pen = state_at(pts.back().x, pts.back().y);
      pen.height_mm = 0;
      pen.pressure = static_cast<float>(pts.back().pressure);
      pen.eraser_end = eraser;
      emit(pen);
    }
    // Lift off and rise out of range.
    const int lift = std::max(settle + 1, static_cast<int>(options.lift_s / period));
    for (int i = 0; i < lift; ++i) {
      dp::PenState pen = state_at(pts.back().x, pts.back().y);
      pen.height_mm = static_cast<float>(0.5 + 15.0 * static_cast<double>(i + 1) / lift);
      pen.eraser_end = eraser;
      emit(pen);
    }
    const int away = std::max(settle + 1, static_cast<int>(options.away_s / period));
    for (int i = 0; i < away; ++i) emit(dp::PenState{});
  }
  return rec;
}

}  // namespace inkshape::replay
