#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "inkshape/host/hid/pen_layout.h"
#include "inkshape/util/expected.h"

// The value syntaxes of quirks files (quirks.cpp): numbers, lists and report layouts.
namespace inkshape::host::detail {

/// A decimal or 0x-hex integer, with an optional leading '-'.
std::optional<std::int64_t> parse_quirk_int(std::string_view s);

/// A decimal floating-point number, nothing else on the line.
std::optional<double> parse_quirk_double(std::string_view s);

/// `s` cut at every `sep` (an empty `s` gives one empty piece).
std::vector<std::string_view> split(std::string_view s, char sep);

/// A field of a ReportLayout: "B.b" (one bit: byte B, bit b) or "B:SIZE[s][:MIN:MAX]"; byte
/// offsets count the report ID byte.
Expected<FieldLocation> parse_field(std::string_view spec);

/// A ReportLayout value: space-separated key=value tokens (id, bytes, skip_if, in_range_inverted
/// and one FieldLocation per pen field); id, x and y are required.
Expected<PenReportLayout> parse_layout(std::string_view value);

}  // namespace inkshape::host::detail
