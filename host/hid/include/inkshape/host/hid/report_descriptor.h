#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "inkshape/util/expected.h"

namespace inkshape::host {

/// A usage with its page: page << 16 | id (HID 1.11 §6.2.2.8 "extended usage").
using Usage = std::uint32_t;
constexpr Usage make_usage(std::uint16_t page, std::uint16_t id) { return static_cast<Usage>(page) << 16 | id; }
constexpr std::uint16_t usage_page(Usage u) { return static_cast<std::uint16_t>(u >> 16); }
constexpr std::uint16_t usage_id(Usage u) { return static_cast<std::uint16_t>(u & 0xFFFF); }

enum class ReportKind { input, output, feature };

struct Collection {
  std::uint8_t type = 0;  // 0 physical, 1 application, 2 logical, ...
  Usage usage = 0;
  int parent = -1;  // index into ReportDescriptor::collections, -1 for top level
  std::size_t byte_offset = 0;
};

/// One main item (Input/Output/Feature) with the global and local state in force for it.
struct ReportField {
  ReportKind kind = ReportKind::input;
  std::uint8_t report_id = 0;    // 0 when the descriptor uses no report IDs
  std::uint32_t bit_offset = 0;  // from the first bit after the report ID byte
  std::uint32_t bit_size = 0;    // Report Size
  std::uint32_t count = 0;       // Report Count
  std::uint32_t flags = 0;       // main item data: bit 0 constant, 1 variable, 2 relative
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 0;
  std::int64_t physical_min = 0;
  std::int64_t physical_max = 0;
  std::uint32_t unit = 0;
  int unit_exponent = 0;
  std::vector<Usage> usages;  // explicit usages, then ranges expanded (capped)
  Usage usage_min = 0;        // the last Usage Minimum/Maximum, for array items
  Usage usage_max = 0;
  int collection = -1;          // innermost collection
  int application = -1;         // enclosing application collection
  std::size_t byte_offset = 0;  // where the main item is in the descriptor

  bool is_constant() const { return flags & 1; }
  bool is_variable() const { return flags & 2; }
  bool is_relative() const { return flags & 4; }
  /// The usage of element `i` of a variable item (the last usage repeats, per HID 1.11 §6.2.2.8).
  Usage usage_at(std::size_t i) const {
    if (usages.empty()) return 0;
    return usages[i < usages.size() ? i : usages.size() - 1];
  }
};

/// Size of one report of a given kind and ID.
struct ReportInfo {
  ReportKind kind = ReportKind::input;
  std::uint8_t report_id = 0;
  std::uint32_t bits = 0;  // payload bits, report ID byte excluded
  /// Bytes on the wire, report ID byte included when the descriptor uses IDs.
  std::size_t wire_bytes(bool uses_ids) const { return (bits + 7) / 8 + (uses_ids ? 1 : 0); }
};

struct ReportDescriptor {
  std::vector<Collection> collections;
  std::vector<ReportField> fields;
  std::vector<ReportInfo> reports;
  bool uses_report_ids = false;
  std::size_t long_items_skipped = 0;

  const ReportInfo* find_report(ReportKind kind, std::uint8_t id) const;
};

/// Parses a HID report descriptor (HID 1.11 §6.2.2): short items of all three kinds, Push/Pop,
/// report IDs, usage ranges, extended usages, nested collections, delimiters; long items skipped.
/// Errors name the problem and the byte offset of the item.
Expected<ReportDescriptor> parse_report_descriptor(std::span<const std::uint8_t> bytes);

/// Parses whitespace-separated hex bytes ("05 0d 09 02", "0x05, 0x0D", ...); `#` starts a comment.
Expected<std::vector<std::uint8_t>> parse_hex_bytes(std::string_view text);

}  // namespace inkshape::host
