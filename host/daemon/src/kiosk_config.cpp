#include "inkshape/host/daemon/kiosk_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <utility>

#include "inkshape/util/config_lines.h"
#include "inkshape/util/text_file.h"

namespace inkshape::host {
namespace {

/// The four numbers of an active-area or pressure-curve line, checked for their key.
Expected<void> apply_four_numbers(const std::string& k, const std::string& v, InkshapedOptions& o) {
  double a, b, c, d;
  if (std::sscanf(v.c_str(), "%lf , %lf , %lf , %lf", &a, &b, &c, &d) != 4 || !std::isfinite(a) ||
      !std::isfinite(b) || !std::isfinite(c) || !std::isfinite(d))
    return make_error(k + " needs four numbers a, b, c, d");
  if (k == "active-area") {
    if (c <= a || d <= b) return make_error("active-area needs x0, y0, x1, y1 with x1 > x0, y1 > y0");
    o.active_area = TabletArea{a, b, c - a, d - b};
    return Ok{};
  }
  if (a < 0 || a > 1 || c < 0 || c > 1 || b < 0 || b > 1 || d < 0 || d > 1)
    return make_error("pressure-curve control points lie in [0, 1]");
  o.pressure_curve = PressureCurve{a, b, c, d};
  return Ok{};
}

/// idle-reset and complete-after (seconds, >= 0) and archive-keep (a count).
Expected<void> apply_kiosk_number(const std::string& k, const std::string& v, InkshapedOptions& o) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !(x >= 0) || x > 1e9)
    return make_error(k + " needs a number >= 0, got \"" + v + "\"");
  if (k == "idle-reset")
    o.idle_reset_s = x;
  else if (k == "complete-after")
    o.complete_after_s = x;
  else if (x != static_cast<double>(static_cast<std::size_t>(x)))
    return make_error("archive-keep needs a whole number");
  else
    o.archive_keep = static_cast<std::size_t>(x);
  return Ok{};
}

}  // namespace

Expected<void> apply_kiosk_config(std::string_view text, const std::string& path, InkshapedOptions& o) {
  auto lines = util::parse_config_lines(text, path, {.trailing_comments = true});
  if (!lines) return lines.error();
  const std::pair<const char*, std::string InkshapedOptions::*> strings[] = {
      {"canvas", &InkshapedOptions::canvas},     {"export", &InkshapedOptions::export_dir},
      {"socket", &InkshapedOptions::socket},     {"log-level", &InkshapedOptions::log_level},
      {"quirks", &InkshapedOptions::quirks_dir}, {"device", &InkshapedOptions::device},
      {"barrel", &InkshapedOptions::barrel},     {"secondary-barrel", &InkshapedOptions::secondary_barrel},
      {"mode", &InkshapedOptions::mode}};
  for (const util::ConfigLine& line : *lines) {
    const std::string where = path + ":" + std::to_string(line.number) + ": ";
    const auto* text_key =
        std::find_if(std::begin(strings), std::end(strings), [&](const auto& e) { return line.key == e.first; });
    if (text_key != std::end(strings)) {
      o.*(text_key->second) = line.value;
    } else if (line.key == "pressure-depth" || line.key == "grab") {
      const auto on = util::parse_config_bool(line.value);
      if (!on) return make_error(where + line.key + " needs on or off (or true, false)");
      (line.key == "grab" ? o.grab : o.pressure_depth) = *on;
    } else if (line.key == "fullscreen") {
      // The viewer's key (inkshape-view --config reads it); checked here so a typo is an error.
      if (!util::parse_config_bool(line.value)) return make_error(where + "fullscreen needs true or false");
    } else if (line.key == "idle-reset" || line.key == "archive-keep" || line.key == "complete-after") {
      if (auto r = apply_kiosk_number(line.key, line.value, o); !r) return make_error(where + r.error().message);
    } else if (line.key == "active-area" || line.key == "pressure-curve") {
      if (auto r = apply_four_numbers(line.key, line.value, o); !r) return make_error(where + r.error().message);
    } else {
      return make_error(where + "unknown key \"" + line.key + "\"");
    }
  }
  return Ok{};
}

Expected<void> apply_kiosk_config_file(const std::string& path, InkshapedOptions& o) {
  auto text = util::read_text_file(path);
  if (!text) return make_error("cannot open config " + path);
  return apply_kiosk_config(*text, path, o);
}

}  // namespace inkshape::host
