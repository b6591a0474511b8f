#include "inkshape/host/pen/normalizer.h"

#include <algorithm>
#include <cmath>

namespace inkshape::host {
namespace {

double span_of(const FieldLocation& f) {
  return static_cast<double>(std::max<std::int64_t>(1, f.logical_max - f.logical_min));
}

}  // namespace

TabletArea tablet_extent(const PenLayout& layout, bool* in_mm) {
  *in_mm = false;
  if (layout.reports.empty()) return {0, 0, 1, 1};
  const PenReportLayout& r = layout.reports.front();
  auto phys = [](const std::optional<FieldLocation>& f) -> std::optional<double> {
    if (!f || !f->physical_min || !f->physical_max) return std::nullopt;
    const double s = *f->physical_max - *f->physical_min;
    return s > 0 ? std::optional(s) : std::nullopt;
  };
  const auto w = phys(r.x), h = phys(r.y);
  if (w && h) {
    *in_mm = true;
    return {0, 0, *w, *h};
  }
  return {0, 0, r.x ? span_of(*r.x) : 1.0, r.y ? span_of(*r.y) : 1.0};
}

Normalizer::Normalizer(const PenLayout& layout, const NormalizerConfig& config)
    : config_(config),
      tablet_(tablet_extent(layout, &in_mm_)),
      mapping_(config.active_area.value_or(tablet_), config.canvas) {
  if (config.pressure_offset) {
    offset_ = *config.pressure_offset;
    offset_fixed_ = true;
  }
  for (const PenReportLayout& l : layout.reports) {
    Ranges r;
    if (l.x) {
      r.x_min = static_cast<double>(l.x->logical_min);
      r.x_span = span_of(*l.x);
    }
    if (l.y) {
      r.y_min = static_cast<double>(l.y->logical_min);
      r.y_span = span_of(*l.y);
    }
    if (l.pressure) {
      r.has_pressure = true;
      r.p_min = static_cast<double>(l.pressure->logical_min);
      r.p_max = static_cast<double>(l.pressure->logical_max);
    }
    r.has_tip = l.tip.has_value();
    r.has_eraser = l.eraser.has_value() || l.invert.has_value();
    auto tilt = [](const std::optional<FieldLocation>& f, double& scale, double& off) {
      if (!f) return false;
      const double lmin = static_cast<double>(f->logical_min), lmax = static_cast<double>(f->logical_max);
      const double pmin = f->physical_min.value_or(lmin), pmax = f->physical_max.value_or(lmax);
      scale = lmax > lmin ? (pmax - pmin) / (lmax - lmin) : 1.0;
      off = pmin - lmin * scale;
      return true;
    };
    r.has_tilt = tilt(l.tilt_x, r.tilt_scale_x, r.tilt_offset_x);
    tilt(l.tilt_y, r.tilt_scale_y, r.tilt_offset_y);
    ranges_.push_back(r);
  }
  if (ranges_.empty()) ranges_.push_back({});
}

PenSample Normalizer::normalize(const DecodedPenReport& rep, double t) {
  const Ranges& r = ranges_[std::min(rep.layout_index, ranges_.size() - 1)];
  PenSample s;
  if (!have_t_ || t > last_t_) last_t_ = t;  // traces may go back in time: time never does here
  have_t_ = true;
  s.t = last_t_;
  place(rep, r, s);
  // The eraser end reports its contact on Eraser (Microsoft pen protocol) or on Tip Switch.
  const bool switch_down = rep.tip || rep.eraser;
  if (!rep.in_range) {
    in_range_ = false;
    approaching_ = false;
    contact_ = false;
    return s;
  }
  if (!in_range_) approaching_ = true;  // proximity in: the next hover samples show the nib's pre-load
  in_range_ = true;
  double p = pressure(rep, r, switch_down);
  update_contact(r, switch_down, p);
  s.contact = contact_;
  s.pressure = contact_ ? config_.curve.apply(p) : 0.0;
  return s;
}

// Position on the canvas (axes swapped and inverted as configured), tool, buttons and tilt.
void Normalizer::place(const DecodedPenReport& rep, const Ranges& r, PenSample& s) const {
  double u = (static_cast<double>(rep.x) - r.x_min) / r.x_span;
  double v = (static_cast<double>(rep.y) - r.y_min) / r.y_span;
  if (config_.swap_axes) std::swap(u, v);
  if (config_.invert_x) u = 1 - u;
  if (config_.invert_y) v = 1 - v;
  double px, py;
  mapping_.to_canvas(tablet_.x + u * tablet_.width, tablet_.y + v * tablet_.height, px, py);
  s.x = std::clamp(px, 0.0, static_cast<double>(config_.canvas.width));
  s.y = std::clamp(py, 0.0, static_cast<double>(config_.canvas.height));
  s.in_range = rep.in_range;
  s.tool = (rep.invert || rep.eraser) ? core::Tool::eraser : core::Tool::pen;
  s.barrel = rep.barrel;
  s.secondary_barrel = rep.secondary_barrel;
  if (r.has_tilt) {
    s.tilt_x = static_cast<double>(rep.tilt_x) * r.tilt_scale_x + r.tilt_offset_x;
    s.tilt_y = static_cast<double>(rep.tilt_y) * r.tilt_scale_y + r.tilt_offset_y;
  }
}

// Pressure in [0, 1] above the offset. The offset (libinput §"tablet-pressure-offset") is the
// smallest pressure a hovering pen reports after proximity-in, lowered whenever a smaller one is
// seen; more than half the range is not an offset but a pen pressed down on arrival, and is ignored.
double Normalizer::pressure(const DecodedPenReport& rep, const Ranges& r, bool switch_down) {
  if (!r.has_pressure) return 0;
  const double raw = static_cast<double>(rep.pressure);
  if (!offset_fixed_) {
    const std::int64_t rel = rep.pressure - static_cast<std::int64_t>(r.p_min);
    if (approaching_ && !switch_down) {
      if (!offset_seen_ || rel < offset_) offset_ = rel;
      offset_seen_ = true;
      if (static_cast<double>(offset_) > (r.p_max - r.p_min) / 2) offset_ = 0;
    } else if (offset_seen_ && rel < offset_) {
      offset_ = std::max<std::int64_t>(0, rel);
    }
  }
  const double lo = r.p_min + static_cast<double>(offset_);
  const double span = r.p_max - lo;
  return span > 0 ? std::clamp((raw - lo) / span, 0.0, 1.0) : 0.0;
}

// Contact with hysteresis on the pressure (down at contact_down, up at contact_up), gated by the
// tip switch when there is one; without pressure, the switch alone (and full pressure).
void Normalizer::update_contact(const Ranges& r, bool switch_down, double& p) {
  if (r.has_pressure) {
    const bool switch_ok = r.has_tip ? switch_down : true;
    if (!contact_)
      contact_ = switch_ok && p >= config_.contact_down;
    else
      contact_ = switch_ok && p > config_.contact_up;
  } else {
    contact_ = switch_down;
    p = contact_ ? 1.0 : 0.0;
  }
  if (contact_) approaching_ = false;
}

}  // namespace inkshape::host
