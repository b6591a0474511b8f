#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

#include "inkshape/host/hid/report_decoder.h"

namespace inkshape::host {

/// How a device's In Range bit behaves, as the kernel's hid-uclogic names it
/// (uclogic_params_pen_inrange): set while the pen is near; set only as the pen leaves
/// (inverted, many UC-Logic tablets in firmware mode); or meaningless (none).
enum class InRangeMode { normal, inverted, none };

/// The mode as logs and quirks spell it ("normal", "inverted", "none").
std::string_view in_range_mode_name(InRangeMode mode);

/// Proximity that follows the pen, not only the descriptor: a pure state machine between the
/// decoder and the normalizer that corrects each report's `in_range`.
/// - A tip-down report (tip or eraser switch) is in proximity, whatever the bit says.
/// - With a mode fixed by a quirk (InRangeInverted, InRangeNone) the bit is read that way.
/// - Otherwise the mode is detected from the reports, within the first proximity cycle: a bit
///   that is clear on `evidence` consecutive tip-down reports, and was never set on one, is
///   inverted (a bit that never changes and stays clear reads the same way: in range whenever
///   the device reports). One set bit under a pressed tip proves it normal for good, so a glitch
///   of a normal tablet cannot flip it.
class ProximityTracker {
 public:
  explicit ProximityTracker(std::optional<InRangeMode> fixed = std::nullopt, std::size_t evidence = 3);

  /// Corrects `report.in_range`.
  void apply(DecodedPenReport& report);

  InRangeMode mode() const { return mode_; }
  /// True once the mode was found from the reports (not given, not the default).
  bool detected() const { return detected_; }

 private:
  void observe(bool bit, bool switch_down);

  bool fixed_ = false;
  InRangeMode mode_ = InRangeMode::normal;
  std::size_t evidence_ = 3;
  std::size_t clear_under_tip_ = 0;  // consecutive tip-down reports with the bit clear
  bool proven_normal_ = false;       // the bit was set under a pressed tip
  bool detected_ = false;
};

}  // namespace inkshape::host
