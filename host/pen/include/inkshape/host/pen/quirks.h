#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "inkshape/host/pen/device_info.h"
#include "inkshape/host/pen/normalizer.h"
#include "inkshape/host/hid/pen_layout.h"
#include "inkshape/host/hid/uclogic_params.h"
#include "inkshape/host/pen/proximity_tracker.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// One device quirk, as read from a `.quirks` data file (libinput's quirks in spirit: sections,
/// Match* keys that select devices, and Attr*/Model* keys that say what to change).
struct Quirk {
  std::string name;    // section title
  std::string origin;  // file:line of the section
  // Matching: every key present must match.
  std::optional<std::uint16_t> vendor_id, product_id;
  std::optional<std::uint16_t> usage_page;  // page of the descriptor's first application collection
  std::optional<std::string> name_contains;
  // What changes.
  std::optional<std::vector<std::uint8_t>> descriptor;  // ReplaceDescriptor: parse these bytes instead
  std::optional<PenReportLayout> layout;                // ReportLayout: a vendor layout, no descriptor needed
  std::optional<double> width_mm, height_mm;            // PhysicalSize
  std::optional<std::int64_t> pressure_offset;          // PressureOffset (logical units)
  std::optional<double> contact_down, contact_up;       // PressureThresholds (fractions of the range)
  std::optional<double> tilt_min, tilt_max;             // TiltRange: what the hardware really sends (degrees)
  std::optional<std::int64_t> pressure_max;             // PressureMax: the real top of a misdeclared range
  bool swap_axes = false, invert_x = false, invert_y = false;
  std::optional<InRangeMode> in_range_mode;  // InRangeInverted=1 or InRangeNone=1
  UclogicInit uclogic = UclogicInit::none;
};

/// Parses the text of one quirks file; errors name the file and line.
Expected<std::vector<Quirk>> parse_quirks(std::string_view text, std::string_view filename);

/// Loads every `*.quirks` file of a directory, in name order.
Expected<std::vector<Quirk>> load_quirks_dir(const std::string& dir);

/// The quirks that apply to a device, in file order (later ones override earlier ones).
std::vector<const Quirk*> match_quirks(const std::vector<Quirk>& quirks, const DeviceInfo& device);

/// Applies the layout part of a quirk (physical size, tilt range) to a discovered layout.
void apply_layout_quirk(const Quirk& quirk, PenLayout& layout);

/// Applies the normalizer part of a quirk (pressure offset, thresholds, axes).
void apply_normalizer_quirk(const Quirk& quirk, NormalizerConfig& config);

/// Where bundled quirks live: $INKSHAPE_QUIRKS_DIR, else the installed data folder next to the
/// program, else the source tree's data/quirks.
std::string default_quirks_dir();

}  // namespace inkshape::host
