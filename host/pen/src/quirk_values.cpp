#include "quirk_values.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "inkshape/util/config_lines.h"

namespace inkshape::host::detail {

using util::trim;

std::optional<std::int64_t> parse_quirk_int(std::string_view s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  bool neg = false;
  if (s.front() == '-') {
    neg = true;
    s.remove_prefix(1);
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s.remove_prefix(2);
  }
  if (s.empty() || s.size() > 16) return std::nullopt;
  std::int64_t v = 0;
  for (char c : s) {
    int d;
    if (c >= '0' && c <= '9')
      d = c - '0';
    else if (base == 16 && std::isxdigit(static_cast<unsigned char>(c)))
      d = std::tolower(c) - 'a' + 10;
    else
      return std::nullopt;
    if (v > (std::numeric_limits<std::int64_t>::max() - d) / base) return std::nullopt;  // past int64
    v = v * base + d;
  }
  return neg ? -v : v;
}

std::optional<double> parse_quirk_double(std::string_view s) {
  const std::string str(trim(s));
  if (str.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(str.c_str(), &end);
  if (end != str.c_str() + str.size() || !std::isfinite(v)) return std::nullopt;  // "nan", "inf" are no value
  return v;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t p = s.find(sep, start);
    out.push_back(s.substr(start, p == std::string_view::npos ? std::string_view::npos : p - start));
    if (p == std::string_view::npos) break;
    start = p + 1;
  }
  return out;
}

namespace {

Expected<FieldLocation> parse_bit(std::string_view spec) {
  const auto parts = split(spec, '.');
  const auto byte = parts.size() == 2 ? parse_quirk_int(parts[0]) : std::nullopt;
  const auto bit = parts.size() == 2 ? parse_quirk_int(parts[1]) : std::nullopt;
  if (!byte || !bit || *bit < 0 || *bit > 7 || *byte < 0) return make_error("expected BYTE.BIT for a one-bit field");
  FieldLocation f;
  f.bit_offset = static_cast<std::uint32_t>(*byte * 8 + *bit);
  f.bit_size = 1;
  f.logical_min = 0;
  f.logical_max = 1;
  return f;
}

}  // namespace

Expected<FieldLocation> parse_field(std::string_view spec) {
  if (spec.find(':') == std::string_view::npos) return parse_bit(spec);
  const auto parts = split(spec, ':');
  if (parts.size() != 2 && parts.size() != 4) return make_error("expected BYTE:BITS[s][:MIN:MAX]");
  FieldLocation f;
  std::string_view size = trim(parts[1]);
  f.is_signed = !size.empty() && size.back() == 's';
  if (f.is_signed) size.remove_suffix(1);
  const auto byte = parse_quirk_int(parts[0]);
  const auto bits = parse_quirk_int(size);
  if (!byte || *byte < 0 || !bits || *bits < 1 || *bits > 32) return make_error("bad byte offset or bit size (1..32)");
  f.bit_offset = static_cast<std::uint32_t>(*byte * 8);
  f.bit_size = static_cast<std::uint32_t>(*bits);
  if (parts.size() == 4) {
    const auto lo = parse_quirk_int(parts[2]), hi = parse_quirk_int(parts[3]);
    if (!lo || !hi || *hi <= *lo) return make_error("bad MIN:MAX range");
    f.logical_min = *lo;
    f.logical_max = *hi;
  } else {
    f.logical_min = f.is_signed ? -(std::int64_t{1} << (*bits - 1)) : 0;
    f.logical_max = f.is_signed ? (std::int64_t{1} << (*bits - 1)) - 1 : (std::int64_t{1} << *bits) - 1;
  }
  return f;
}

namespace {

/// The pen fields a ReportLayout names, each with where it goes.
constexpr std::array<std::pair<std::string_view, std::optional<FieldLocation> PenReportLayout::*>, 11> kLayoutFields = {
    {
        {"x", &PenReportLayout::x},
        {"y", &PenReportLayout::y},
        {"pressure", &PenReportLayout::pressure},
        {"tilt_x", &PenReportLayout::tilt_x},
        {"tilt_y", &PenReportLayout::tilt_y},
        {"in_range", &PenReportLayout::in_range},
        {"tip", &PenReportLayout::tip},
        {"barrel", &PenReportLayout::barrel},
        {"secondary_barrel", &PenReportLayout::secondary_barrel},
        {"invert", &PenReportLayout::invert},
        {"eraser", &PenReportLayout::eraser},
    }};

/// One non-field token of a ReportLayout (id, bytes, skip_if, in_range_inverted); false when the
/// key is not one of them.
Expected<bool> parse_layout_setting(const std::string& key, std::string_view v, PenReportLayout& l) {
  if (key == "id") {
    const auto n = parse_quirk_int(v);
    if (!n || *n < 0 || *n > 255) return make_error("id must be 0..255");
    l.report_id = static_cast<std::uint8_t>(*n);
    l.uses_report_id = *n != 0;
  } else if (key == "bytes") {
    const auto n = parse_quirk_int(v);
    if (!n || *n < 1 || *n > 4096) return make_error("bytes must be 1..4096");
    l.report_bytes = static_cast<std::size_t>(*n);
  } else if (key == "in_range_inverted") {
    l.in_range_inverted = v == "1";
  } else if (key == "skip_if") {
    const auto parts = split(v, ':');
    const auto b = parts.size() == 3 ? parse_quirk_int(parts[0]) : std::nullopt;
    const auto m = parts.size() == 3 ? parse_quirk_int(parts[1]) : std::nullopt;
    const auto val = parts.size() == 3 ? parse_quirk_int(parts[2]) : std::nullopt;
    if (!b || !m || !val || *b < 0 || *m < 0 || *m > 255 || *val < 0 || *val > 255)
      return make_error("skip_if needs BYTE:MASK:VALUE");
    l.skip_if.push_back(
        {static_cast<std::uint32_t>(*b), static_cast<std::uint8_t>(*m), static_cast<std::uint8_t>(*val)});
  } else {
    return false;
  }
  return true;
}

}  // namespace

Expected<PenReportLayout> parse_layout(std::string_view value) {
  PenReportLayout l;
  std::istringstream in{std::string(value)};
  std::string tok;
  bool have_id = false;
  while (in >> tok) {
    const std::size_t eq = tok.find('=');
    if (eq == std::string::npos) return make_error("\"" + tok + "\" is not key=value");
    const std::string key = tok.substr(0, eq);
    const std::string_view v = std::string_view(tok).substr(eq + 1);
    auto setting = parse_layout_setting(key, v, l);
    if (!setting) return setting.error();
    have_id = have_id || key == "id";
    if (*setting) continue;
    const auto field =
        std::find_if(kLayoutFields.begin(), kLayoutFields.end(), [&](const auto& e) { return e.first == key; });
    if (field == kLayoutFields.end()) return make_error("unknown layout key \"" + key + "\"");
    auto f = parse_field(v);
    if (!f) return make_error(key + ": " + f.error().message);
    l.*(field->second) = *f;
  }
  if (!have_id) return make_error("ReportLayout needs id=N (0 for reports without an ID)");
  if (!l.x || !l.y) return make_error("ReportLayout needs x and y");
  return l;
}

}  // namespace inkshape::host::detail
