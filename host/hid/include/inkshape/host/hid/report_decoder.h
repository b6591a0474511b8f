#pragma once

#include <cstdint>
#include <optional>
#include <span>

#include "inkshape/host/hid/pen_layout.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// One decoded pen report, in the device's logical units.
struct DecodedPenReport {
  std::size_t layout_index = 0;  // which PenReportLayout of the PenLayout decoded it
  bool in_range = true;          // devices without In Range are in range whenever they report
  bool has_in_range = false;     // the layout has an In Range field (proximity_tracker.h corrects it)
  bool tip = false, barrel = false, secondary_barrel = false, invert = false, eraser = false;
  std::int64_t x = 0, y = 0, pressure = 0, tilt_x = 0, tilt_y = 0;
};

/// Reads the value at `loc` from a report (HID bit order: little-endian, LSB first); sign-extends
/// signed fields. The caller guarantees the bits lie inside `report`.
std::int64_t extract_field(std::span<const std::uint8_t> report, const FieldLocation& loc);

/// Decodes input reports of one device with the layout found in its descriptor (or a quirk's).
class ReportDecoder {
 public:
  explicit ReportDecoder(PenLayout layout);

  /// A pen report, std::nullopt for a report that carries no pen data (another ID, a pad
  /// report), or an error for a report too short for its layout. Longer reports than declared
  /// are decoded (KYE M406 sends 8 bytes for a 6-byte report). Once a report of a higher-ranked
  /// layout has arrived, reports of lower-ranked ones are not pen data any more (the same motion
  /// sent twice under two IDs, as 10moons does, is taken once).
  Expected<std::optional<DecodedPenReport>> decode(std::span<const std::uint8_t> report);

  const PenLayout& layout() const { return layout_; }

 private:
  PenLayout layout_;
  std::int16_t by_id_[256];      // layout index per report ID, -1 for none
  std::uint32_t min_bits_[256];  // bits each layout needs to be decodable
  int best_rank_seen_ = -1;
};

}  // namespace inkshape::host
