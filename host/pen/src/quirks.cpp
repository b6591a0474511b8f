#include "inkshape/host/pen/quirks.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "inkshape/util/config_lines.h"
#include "inkshape/util/text_file.h"

#include "quirk_values.h"

namespace inkshape::host {
namespace {

using detail::parse_quirk_double;
using detail::parse_quirk_int;
using detail::split;
using util::trim;

/// Reads one key's value into a quirk; the error says what the value should be.
using KeyParser = Expected<void> (*)(std::string_view key, std::string_view value, Quirk& q);

Expected<void> match_vid_pid(std::string_view, std::string_view value, Quirk& q) {
  const auto parts = split(value, ':');
  const auto v = parts.size() == 2 ? parse_quirk_int("0x" + std::string(trim(parts[0]))) : std::nullopt;
  const auto p = parts.size() == 2 ? parse_quirk_int("0x" + std::string(trim(parts[1]))) : std::nullopt;
  if (!v || !p || *v > 0xFFFF || *p > 0xFFFF) return make_error("MatchVidPid needs VVVV:PPPP in hex");
  q.vendor_id = static_cast<std::uint16_t>(*v);
  q.product_id = static_cast<std::uint16_t>(*p);
  return Ok{};
}

Expected<void> match_usage_page(std::string_view, std::string_view value, Quirk& q) {
  const auto n = parse_quirk_int(value);
  if (!n || *n < 0 || *n > 0xFFFF) return make_error("MatchUsagePage needs a 16-bit page");
  q.usage_page = static_cast<std::uint16_t>(*n);
  return Ok{};
}

Expected<void> match_name(std::string_view, std::string_view value, Quirk& q) {
  q.name_contains = std::string(value);
  return Ok{};
}

Expected<void> replace_descriptor(std::string_view, std::string_view value, Quirk& q) {
  auto bytes = parse_hex_bytes(value);
  if (!bytes) return bytes.error();
  q.descriptor = std::move(*bytes);
  return Ok{};
}

Expected<void> report_layout(std::string_view, std::string_view value, Quirk& q) {
  auto layout = detail::parse_layout(value);
  if (!layout) return layout.error();
  layout->source = "quirk \"" + q.name + "\"";
  q.layout = std::move(*layout);
  return Ok{};
}

constexpr double kMaxSizeMm = 10'000;  // no tablet is larger; keeps unit conversions finite

Expected<void> physical_size(std::string_view, std::string_view value, Quirk& q) {
  const std::size_t x = value.find('x');
  const auto w = x == std::string_view::npos ? std::nullopt : parse_quirk_double(value.substr(0, x));
  const auto h = x == std::string_view::npos ? std::nullopt : parse_quirk_double(value.substr(x + 1));
  if (!w || !h || *w <= 0 || *h <= 0 || *w > kMaxSizeMm || *h > kMaxSizeMm)
    return make_error("PhysicalSize needs WIDTHxHEIGHT in millimetres (at most 10 m)");
  q.width_mm = *w;
  q.height_mm = *h;
  return Ok{};
}

Expected<void> pressure_offset(std::string_view, std::string_view value, Quirk& q) {
  const auto n = parse_quirk_int(value);
  if (!n || *n < 0) return make_error("PressureOffset needs a non-negative integer");
  q.pressure_offset = *n;
  return Ok{};
}

Expected<void> pressure_max(std::string_view, std::string_view value, Quirk& q) {
  const auto n = parse_quirk_int(value);
  if (!n || *n < 1) return make_error("PressureMax needs a positive integer");
  q.pressure_max = *n;
  return Ok{};
}

/// Two numbers "A:B".
std::optional<std::pair<double, double>> number_pair(std::string_view value) {
  const auto parts = split(value, ':');
  if (parts.size() != 2) return std::nullopt;
  const auto a = parse_quirk_double(parts[0]), b = parse_quirk_double(parts[1]);
  if (!a || !b) return std::nullopt;
  return std::pair{*a, *b};
}

Expected<void> pressure_thresholds(std::string_view, std::string_view value, Quirk& q) {
  const auto du = number_pair(value);
  if (!du || du->second >= du->first || du->second < 0 || du->first > 1)
    return make_error("PressureThresholds needs DOWN:UP fractions with 0 <= UP < DOWN <= 1");
  q.contact_down = du->first;
  q.contact_up = du->second;
  return Ok{};
}

Expected<void> tilt_range(std::string_view, std::string_view value, Quirk& q) {
  const auto range = number_pair(value);
  if (!range || range->second <= range->first || range->first < -180 || range->second > 180)
    return make_error("TiltRange needs MIN:MAX degrees, -180 <= MIN < MAX <= 180");
  q.tilt_min = range->first;
  q.tilt_max = range->second;
  return Ok{};
}

/// A quirk flag's value: 0 or 1.
Expected<bool> flag_value(std::string_view key, std::string_view value) {
  if (value != "0" && value != "1") return make_error(std::string(key) + " needs 0 or 1");
  return value == "1";
}

template <bool Quirk::*flag>
Expected<void> boolean(std::string_view key, std::string_view value, Quirk& q) {
  auto on = flag_value(key, value);
  if (!on) return on.error();
  q.*flag = *on;
  return Ok{};
}

/// InRangeInverted=1 / InRangeNone=1: the kernel's uclogic pen in-range types for a model whose
/// In Range bit is known to be inverted or meaningless (the generic detection of
/// proximity_tracker.h covers the models no quirk names).
template <InRangeMode mode>
Expected<void> in_range(std::string_view key, std::string_view value, Quirk& q) {
  auto on = flag_value(key, value);
  if (!on) return on.error();
  if (*on) q.in_range_mode = mode;
  return Ok{};
}

Expected<void> uclogic_init(std::string_view, std::string_view value, Quirk& q) {
  if (value == "v1")
    q.uclogic = UclogicInit::v1;
  else if (value == "v2")
    q.uclogic = UclogicInit::v2;
  else if (value == "none")
    q.uclogic = UclogicInit::none;
  else
    return make_error("UclogicInit needs v1, v2 or none");
  return Ok{};
}

/// Every key a quirks file may use (README, "Device quirks").
constexpr std::array<std::pair<std::string_view, KeyParser>, 16> kKeys = {{
    {"MatchVidPid", match_vid_pid},
    {"MatchUsagePage", match_usage_page},
    {"MatchName", match_name},
    {"ReplaceDescriptor", replace_descriptor},
    {"ReportLayout", report_layout},
    {"PhysicalSize", physical_size},
    {"PressureOffset", pressure_offset},
    {"PressureMax", pressure_max},
    {"PressureThresholds", pressure_thresholds},
    {"TiltRange", tilt_range},
    {"SwapAxes", boolean<&Quirk::swap_axes>},
    {"InvertX", boolean<&Quirk::invert_x>},
    {"InvertY", boolean<&Quirk::invert_y>},
    {"UclogicInit", uclogic_init},
    {"InRangeInverted", in_range<InRangeMode::inverted>},
    {"InRangeNone", in_range<InRangeMode::none>},
}};

}  // namespace

Expected<std::vector<Quirk>> parse_quirks(std::string_view text, std::string_view filename) {
  auto lines = util::parse_config_lines(text, filename, {.sections = true});
  if (!lines) return lines.error();
  std::vector<Quirk> out;
  for (const util::ConfigLine& line : *lines) {
    auto err = [&](const std::string& what) {
      return make_error(std::string(filename) + ":" + std::to_string(line.number) + ": " + what);
    };
    if (line.section) {
      Quirk q;
      q.name = line.key;
      q.origin = std::string(filename) + ":" + std::to_string(line.number);
      out.push_back(std::move(q));
      continue;
    }
    const auto key = std::find_if(kKeys.begin(), kKeys.end(), [&](const auto& k) { return k.first == line.key; });
    if (key == kKeys.end()) return err("unknown key \"" + line.key + "\"");
    if (auto parsed = key->second(line.key, line.value, out.back()); !parsed) return err(parsed.error().message);
  }
  for (const Quirk& q : out)
    if (!q.vendor_id && !q.usage_page && !q.name_contains)
      return make_error(q.origin + ": section \"" + q.name + "\" has no Match key and would apply to every device");
  return out;
}

Expected<std::vector<Quirk>> load_quirks_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return make_error("quirks folder " + dir + " does not exist");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".quirks") files.push_back(e.path());
  if (ec) return make_error("cannot list quirks folder " + dir + ": " + ec.message());
  std::sort(files.begin(), files.end());
  std::vector<Quirk> all;
  for (const fs::path& p : files) {
    auto text = util::read_text_file(p.string());
    if (!text) return text.error();
    auto qs = parse_quirks(*text, p.filename().string());
    if (!qs) return qs.error();
    for (Quirk& q : *qs) all.push_back(std::move(q));
  }
  return all;
}

std::vector<const Quirk*> match_quirks(const std::vector<Quirk>& quirks, const DeviceInfo& d) {
  std::optional<std::uint16_t> page;
  if (auto parsed = parse_report_descriptor(d.report_descriptor)) {
    for (const Collection& c : parsed->collections)
      if (c.type == 1) {
        page = usage_page(c.usage);
        break;
      }
  }
  std::vector<const Quirk*> out;
  for (const Quirk& q : quirks) {
    if (q.vendor_id && (*q.vendor_id != d.vendor_id || *q.product_id != d.product_id)) continue;
    if (q.usage_page && (!page || *page != *q.usage_page)) continue;
    if (q.name_contains && d.name.find(*q.name_contains) == std::string::npos) continue;
    out.push_back(&q);
  }
  return out;
}

void apply_layout_quirk(const Quirk& q, PenLayout& layout) {
  for (PenReportLayout& r : layout.reports) {
    if (q.width_mm && r.x) {
      r.x->physical_min = 0.0;
      r.x->physical_max = *q.width_mm;
    }
    if (q.height_mm && r.y) {
      r.y->physical_min = 0.0;
      r.y->physical_max = *q.height_mm;
    }
    if (q.pressure_max && r.pressure) r.pressure->logical_max = *q.pressure_max;
    if (q.tilt_min) {
      // The hardware sends degrees in the real range: the declared logical range is wrong.
      for (auto* t : {&r.tilt_x, &r.tilt_y}) {
        if (!*t) continue;
        (*t)->logical_min = static_cast<std::int64_t>(*q.tilt_min);
        (*t)->logical_max = static_cast<std::int64_t>(*q.tilt_max);
        (*t)->physical_min = *q.tilt_min;
        (*t)->physical_max = *q.tilt_max;
      }
    }
  }
}

void apply_normalizer_quirk(const Quirk& q, NormalizerConfig& c) {
  if (q.pressure_offset) c.pressure_offset = q.pressure_offset;
  if (q.contact_down) {
    c.contact_down = *q.contact_down;
    c.contact_up = *q.contact_up;
  }
  if (q.swap_axes) c.swap_axes = true;
  if (q.invert_x) c.invert_x = !c.invert_x;
  if (q.invert_y) c.invert_y = !c.invert_y;
}

std::string default_quirks_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("INKSHAPE_QUIRKS_DIR"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "inkshape" / "quirks";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return INKSHAPE_QUIRKS_SOURCE_DIR;
}

}  // namespace inkshape::host
