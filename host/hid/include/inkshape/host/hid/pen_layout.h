#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "inkshape/host/hid/report_descriptor.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// Where one value sits in a report, counted from the first byte on the wire (report ID
/// included), and the range it declares.
struct FieldLocation {
  std::uint32_t bit_offset = 0;
  std::uint32_t bit_size = 1;
  bool is_signed = false;
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 1;
  /// Physical extent in millimetres (X/Y) or degrees (tilt), when the descriptor's units say so.
  std::optional<double> physical_min;
  std::optional<double> physical_max;

  friend bool operator==(const FieldLocation&, const FieldLocation&) = default;
};

/// A condition that marks a report as not carrying pen data (vendor layouts mix pad and pen
/// reports under one ID): the report is skipped when (byte & mask) == value.
struct ReportFilter {
  std::uint32_t byte = 0;
  std::uint8_t mask = 0;
  std::uint8_t value = 0;
  friend bool operator==(const ReportFilter&, const ReportFilter&) = default;
};

/// Every pen field of one input report.
struct PenReportLayout {
  std::uint8_t report_id = 0;
  bool uses_report_id = false;
  std::size_t report_bytes = 0;  // declared size on the wire, ID included
  std::optional<FieldLocation> x, y, pressure, tilt_x, tilt_y;
  std::optional<FieldLocation> in_range, tip, barrel, secondary_barrel, invert, eraser;
  bool in_range_inverted = false;  // UC-Logic v1 reports send 1 for "out of range"
  std::vector<ReportFilter> skip_if;
  std::string source;  // where the layout came from: "Digitizers Pen collection", a quirk name
  int rank = 100;      // how pen-like its collection is; higher wins when several arrive
};

/// The pen of one device: the reports that may carry it, best ranked first (often one; several on
/// Wacom and Surface, and on tablets that declare a pen but send a pointer).
struct PenLayout {
  std::vector<PenReportLayout> reports;
  std::string application;  // the collection's name, e.g. "Digitizers / Pen"
};

/// Finds the pen in a parsed descriptor from usages alone (no tablet model is known): the
/// Digitizers Pen or Digitizer application collection, Wacom's vendor page 0xFF0D that mirrors it,
/// or, failing both, an application with X, Y and Tip Pressure (Huion H610's "mouse").
/// Errors with "no pen collection" when there is none.
Expected<PenLayout> discover_pen(const ReportDescriptor& descriptor);

/// The physical length of a field in millimetres, from Unit and Unit Exponent (HID 1.11 §6.2.2.7):
/// only SI (cm) and English (inch) linear units of length exponent 1 count.
std::optional<double> field_length_mm(const ReportField& f, std::int64_t value);

/// A human-readable name for a usage ("Digitizers / Tip Pressure", "0xff0d / 0x0130").
std::string usage_name(Usage u);

}  // namespace inkshape::host
