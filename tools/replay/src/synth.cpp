#include "inkshape/replay/synth.h"

#include <algorithm>
#include <cmath>

#include "inkshape/core/sketch/errors.h"
#include "inkshape/device_proto/firmware.h"
#include "inkshape/device_proto/report_descriptor.h"
#include "inkshape/host/pen/canvas_mapping.h"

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

/// The reference tablet's device entry of a recording (device-proto's identity and descriptor).
host::RecordedDevice reference_device() {
  host::RecordedDevice dev;
  dev.name = dp::kProductName;
  dev.vendor_id = dp::kVendorId;
  dev.product_id = dp::kProductId;
  dev.has_ids = true;
  const auto desc = dp::report_descriptor();
  dev.descriptor.assign(desc.begin(), desc.end());
  return dev;
}

/// Drives the firmware model sample by sample and records what it sends.
class TraceSynth {
 public:
  TraceSynth(const core::Canvas& canvas, const SynthOptions& options)
      : options_(options),
        fc_(firmware_config(options)),
        fw_(fc_),
        period_(fw_.sample_period_us() / 1e6),
        mapping_({0, 0, static_cast<double>(dp::kLogicalMaxX) / dp::kUnitsPerMm,
                  static_cast<double>(dp::kLogicalMaxY) / dp::kUnitsPerMm},
                 canvas),
        settle_(fc_.debounce_samples + 1) {
    rec_.devices.push_back(reference_device());
  }

  /// Hover approach, contact held until the debounced tip is down, the path, lift-off, away.
  void stroke(const std::vector<TimedPoint>& pts, bool eraser, bool barrel) {
    barrel_ = barrel;
    const int approach = std::max(settle_ + 1, static_cast<int>(options_.approach_s / period_));
    for (int i = 0; i < approach; ++i)  // descend from 15 mm to the surface above the first point
      emit(pen_at(pts.front(), static_cast<float>(15.0 * (1.0 - static_cast<double>(i + 1) / approach) + 0.5), eraser,
                  false));
    for (int i = 0; i < settle_; ++i) emit(pen_at(pts.front(), 0, eraser, true));
    path(pts, eraser);
    for (int i = 0; i < settle_; ++i) emit(pen_at(pts.back(), 0, eraser, true));
    const int lift = std::max(settle_ + 1, static_cast<int>(options_.lift_s / period_));
    for (int i = 0; i < lift; ++i)  // lift off and rise out of range
      emit(pen_at(pts.back(), static_cast<float>(0.5 + 15.0 * static_cast<double>(i + 1) / lift), eraser, false));
    const int away = std::max(settle_ + 1, static_cast<int>(options_.away_s / period_));
    barrel_ = false;
    for (int i = 0; i < away; ++i) emit(dp::PenState{});
  }

  host::Recording take() { return std::move(rec_); }

 private:
  static dp::FirmwareConfig firmware_config(const SynthOptions& options) {
    dp::FirmwareConfig fc;
    fc.report_rate_hz = options.rate_hz;
    return fc;
  }

  dp::PenState state_at(double px, double py) const {
    dp::PenState pen;
    double tx, ty;
    mapping_.to_tablet(px, py, tx, ty);
    pen.x_mm = static_cast<float>(tx);
    pen.y_mm = static_cast<float>(ty);
    pen.barrel = barrel_;
    return pen;
  }

  dp::PenState pen_at(const TimedPoint& p, float height_mm, bool eraser, bool pressing) const {
    dp::PenState pen = state_at(p.x, p.y);
    pen.height_mm = height_mm;
    if (pressing) pen.pressure = static_cast<float>(p.pressure);
    pen.eraser_end = eraser;
    return pen;
  }

  /// Along the path in contact, sampled at the firmware's rate.
  void path(const std::vector<TimedPoint>& pts, bool eraser) {
    const double duration = pts.back().t;
    std::size_t seg = 0;
    for (double t = period_; t < duration; t += period_) {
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
  }

  void emit(const dp::PenState& pen) {
    std::uint8_t buf[dp::kPenReportSize];
    std::size_t n = 0;
    if (fw_.sample(pen, buf, &n) == dp::Status::ok && n > 0)
      rec_.events.push_back({0, static_cast<std::int64_t>(std::llround(static_cast<double>(sample_) * period_ * 1e6)),
                             std::vector<std::uint8_t>(buf, buf + n), 0});
    ++sample_;
  }

  SynthOptions options_;
  dp::FirmwareConfig fc_;
  dp::Firmware fw_;
  double period_;
  host::CanvasMapping mapping_;
  int settle_;  // samples a switch needs to be seen
  host::Recording rec_;
  std::int64_t sample_ = 0;
  bool barrel_ = false;  // held through the stroke being drawn
};

}  // namespace

host::Recording synthesize_trace(const core::Sketch& sketch, const SynthOptions& options) {
  TraceSynth synth(sketch.canvas, options);
  for (std::size_t b : options.barrel_strokes)
    if (b >= sketch.strokes.size())
      throw core::InvalidInput("barrel stroke " + std::to_string(b + 1) + " of " +
                               std::to_string(sketch.strokes.size()) + " does not exist");
  for (std::size_t si = 0; si < sketch.strokes.size(); ++si) {
    const core::Stroke& stroke = sketch.strokes[si];
    if (stroke.points.empty()) throw core::InvalidInput("strokes[" + std::to_string(si) + "] has no points");
    const bool barrel =
        std::find(options.barrel_strokes.begin(), options.barrel_strokes.end(), si) != options.barrel_strokes.end();
    synth.stroke(timed_points(stroke, options.speed_px_per_s), stroke.tool == core::Tool::eraser, barrel);
  }
  return synth.take();
}

}  // namespace inkshape::replay
