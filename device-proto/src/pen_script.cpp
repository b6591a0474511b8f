#include "inkshape/device_proto/pen_script.h"

namespace inkshape::device_proto {
namespace {

constexpr float kAway = 100;  // far above the 10 mm proximity range

// Each segment starts where the previous one ended; heights: 0 touching, 3-6 mm hovering.
constexpr ScriptSegment kDemo[] = {
    {200, 40, 40, 40, 40, kAway},
    {200, 40, 40, 50, 40, 5, 0, 0, 10, 10, -5, -5},
    {500, 50, 40, 110, 40, 0, 0.3f, 0.8f, 10, 30, -5, 5, 15},  // arched stroke, pressure up
    {100, 110, 40, 115, 45, 3, 0, 0, 30, 20, 5, 0},
    {100, 115, 45, 120, 60, 3, 0, 0, 20, 20, 0, 0, 0, true},  // barrel click while hovering
    {50, 120, 60, 120, 60, 3, 0, 0, 20, 20},
    {50, 120, 60, 120, 60, 3, 0, 0, 20, 20, 0, 0, 0, true},          // barrel down before touching
    {500, 120, 60, 60, 90, 0, 0.9f, 0.2f, 20, -20, 0, 15, 0, true},  // stroke, barrel held
    {100, 60, 90, 60, 90, 6, 0, 0, -20, -20, 15, 15, 0, true},
    {100, 60, 90, 60, 90, 6, 0, 0, -20, -20, 15, 15},  // barrel up after lifting
    {200, 60, 90, 60, 90, kAway},
    {200, 30, 100, 30, 100, 4, 0, 0, 0, 0, 0, 0, 0, false, false, true},  // eraser end in
    {400, 30, 100, 90, 100, 0, 0.5f, 0.5f, 0, 0, 0, 0, 0, false, false, true},
    {200, 90, 100, 90, 100, 4, 0, 0, 0, 0, 0, 0, 0, false, false, true},
    {200, 90, 100, 90, 100, kAway},
    {200, 140, 20, 140, 20, 5, 0, 0, -10, -10, -10, -10, 0, false, true},  // secondary click
    {100, 140, 20, 140, 20, 5, 0, 0, -10, -10, -10, -10},
    {250, 140, 20, 180, 20, 0, 0.6f, 0.6f, -10, -10, -10, -10},  // closed square loop
    {250, 180, 20, 180, 60, 0, 0.6f, 0.7f, -10, -10, -10, -10},
    {250, 180, 60, 140, 60, 0, 0.7f, 0.6f, -10, -10, -10, -10},
    {250, 140, 60, 140, 20, 0, 0.6f, 0.6f, -10, -10, -10, -10},
    {200, 140, 20, 140, 20, 5},
    {200, 140, 20, 140, 20, kAway},
};

float lerp(float a, float b, float u) { return a + (b - a) * u; }

PenState pen_in(const ScriptSegment& s, float u) {
  PenState p;
  p.x_mm = lerp(s.from_x, s.to_x, u);
  p.y_mm = lerp(s.from_y, s.to_y, u) + s.bump_mm * 4 * u * (1 - u);
  p.height_mm = s.height_mm;
  p.pressure = lerp(s.pressure_from, s.pressure_to, u);
  p.tilt_x_deg = lerp(s.tilt_x_from, s.tilt_x_to, u);
  p.tilt_y_deg = lerp(s.tilt_y_from, s.tilt_y_to, u);
  p.barrel = s.barrel;
  p.secondary_barrel = s.secondary_barrel;
  p.eraser_end = s.eraser_end;
  return p;
}

}  // namespace

std::span<const ScriptSegment> demo_script() { return kDemo; }

std::uint32_t script_duration_us(std::span<const ScriptSegment> script) {
  std::uint32_t total = 0;
  for (const ScriptSegment& s : script) total += s.duration_ms * 1000u;
  return total;
}

PenState script_pen_at(std::span<const ScriptSegment> script, std::uint32_t t_us) {
  if (script.empty()) return {};
  std::uint32_t start = 0;
  for (const ScriptSegment& s : script) {
    const std::uint32_t length = s.duration_ms * 1000u;
    if (t_us < start + length) return pen_in(s, static_cast<float>(t_us - start) / static_cast<float>(length));
    start += length;
  }
  return pen_in(script.back(), 1);
}

void ScriptedPen::restart(std::uint32_t period_us) {
  period_us_ = period_us;
  t_us_ = 0;
  segment_ = 0;
  segment_start_us_ = 0;
}

bool ScriptedPen::scan(PenState& out) {
  if (t_us_ >= duration_us_) return false;
  while (t_us_ >= segment_start_us_ + script_[segment_].duration_ms * 1000u) {
    segment_start_us_ += script_[segment_].duration_ms * 1000u;
    ++segment_;
  }
  const float length = static_cast<float>(script_[segment_].duration_ms * 1000u);
  out = pen_in(script_[segment_], static_cast<float>(t_us_ - segment_start_us_) / length);
  t_us_ += period_us_;
  return true;
}

}  // namespace inkshape::device_proto
