#include "inkshape/host/pen/proximity_tracker.h"

namespace inkshape::host {

std::string_view in_range_mode_name(InRangeMode mode) {
  switch (mode) {
    case InRangeMode::normal: return "normal";
    case InRangeMode::inverted: return "inverted";
    case InRangeMode::none: return "none";
  }
  return "normal";
}

ProximityTracker::ProximityTracker(std::optional<InRangeMode> fixed, std::size_t evidence)
    : fixed_(fixed.has_value()), mode_(fixed.value_or(InRangeMode::normal)), evidence_(evidence < 1 ? 1 : evidence) {}

void ProximityTracker::observe(bool bit, bool switch_down) {
  if (fixed_ || detected_ || proven_normal_ || !switch_down) return;
  if (bit) {
    proven_normal_ = true;
    clear_under_tip_ = 0;
    return;
  }
  if (++clear_under_tip_ >= evidence_) {
    mode_ = InRangeMode::inverted;
    detected_ = true;
  }
}

void ProximityTracker::apply(DecodedPenReport& report) {
  if (!report.has_in_range) return;  // devices without In Range are in range whenever they report
  const bool bit = report.in_range;
  const bool switch_down = report.tip || report.eraser;
  observe(bit, switch_down);
  switch (mode_) {
    case InRangeMode::normal: report.in_range = bit; break;
    case InRangeMode::inverted: report.in_range = !bit; break;
    case InRangeMode::none: report.in_range = true; break;
  }
  if (switch_down) report.in_range = true;
}

}  // namespace inkshape::host
