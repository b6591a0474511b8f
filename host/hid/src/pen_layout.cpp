#include "inkshape/host/hid/pen_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace inkshape::host {
namespace {

constexpr std::uint16_t kGenericDesktop = 0x01;
constexpr std::uint16_t kButtonPage = 0x09;
constexpr std::uint16_t kDigitizers = 0x0D;
constexpr std::uint16_t kWacomDigitizers = 0xFF0D;

// Wacom's vendor page 0xFF0D mirrors the Digitizers page (0xff0d00xx = Digitizers 0xxx) and
// embeds Generic Desktop usages as 0xff0d01xx, as the kernel's wacom_equivalent_usage() does.
Usage equivalent_usage(Usage u) {
  if (usage_page(u) != kWacomDigitizers) return u;
  const std::uint16_t id = usage_id(u);
  if ((id >> 8) == 0x00) return make_usage(kDigitizers, id & 0xFF);
  if ((id >> 8) == 0x01) return make_usage(kGenericDesktop, id & 0xFF);
  return u;
}

enum class Role {
  x,
  y,
  pressure,
  tilt_x,
  tilt_y,
  in_range,
  tip,
  barrel,
  secondary_barrel,
  secondary_tip,
  invert,
  eraser,
  button1,
  button2,
  button3
};

std::optional<Role> role_of(Usage u) {
  switch (u) {
    case make_usage(kGenericDesktop, 0x30): return Role::x;
    case make_usage(kGenericDesktop, 0x31): return Role::y;
    case make_usage(kDigitizers, 0x30): return Role::pressure;
    case make_usage(kDigitizers, 0x3D): return Role::tilt_x;
    case make_usage(kDigitizers, 0x3E): return Role::tilt_y;
    case make_usage(kDigitizers, 0x32): return Role::in_range;
    case make_usage(kDigitizers, 0x42): return Role::tip;
    case make_usage(kDigitizers, 0x43): return Role::secondary_tip;
    case make_usage(kDigitizers, 0x44): return Role::barrel;
    case make_usage(kDigitizers, 0x5A): return Role::secondary_barrel;
    case make_usage(kDigitizers, 0x3C): return Role::invert;
    case make_usage(kDigitizers, 0x45): return Role::eraser;
    case make_usage(kButtonPage, 0x01): return Role::button1;
    case make_usage(kButtonPage, 0x02): return Role::button2;
    case make_usage(kButtonPage, 0x03): return Role::button3;
    default: return std::nullopt;
  }
}

std::optional<double> field_angle_deg(const ReportField& f, std::int64_t value) {
  const double v = static_cast<double>(value) * std::pow(10.0, f.unit_exponent);
  if (f.unit == 0x14) return v;                                   // English rotation: degrees
  if (f.unit == 0x12) return v * 180.0 / 3.14159265358979323846;  // SI rotation: radians
  return std::nullopt;
}

/// The pen roles found in each report of one application collection.
struct Candidate {
  std::map<std::uint8_t, std::map<Role, FieldLocation>> roles;
};

}  // namespace

std::optional<double> field_length_mm(const ReportField& f, std::int64_t value) {
  if ((f.unit & ~0xFFu) != 0 || ((f.unit >> 4) & 0xF) != 1) return std::nullopt;
  const double v = static_cast<double>(value) * std::pow(10.0, f.unit_exponent);
  if ((f.unit & 0xF) == 1) return v * 10.0;  // SI linear: centimetres
  if ((f.unit & 0xF) == 3) return v * 25.4;  // English linear: inches
  return std::nullopt;
}

std::string usage_name(Usage u) {
  static const std::map<Usage, const char*> names = {
      {make_usage(kGenericDesktop, 0x01), "Generic Desktop / Pointer"},
      {make_usage(kGenericDesktop, 0x02), "Generic Desktop / Mouse"},
      {make_usage(kGenericDesktop, 0x06), "Generic Desktop / Keyboard"},
      {make_usage(kGenericDesktop, 0x30), "Generic Desktop / X"},
      {make_usage(kGenericDesktop, 0x31), "Generic Desktop / Y"},
      {make_usage(kDigitizers, 0x01), "Digitizers / Digitizer"},
      {make_usage(kDigitizers, 0x02), "Digitizers / Pen"},
      {make_usage(kDigitizers, 0x04), "Digitizers / Touch Screen"},
      {make_usage(kDigitizers, 0x05), "Digitizers / Touch Pad"},
      {make_usage(kDigitizers, 0x20), "Digitizers / Stylus"},
      {make_usage(kDigitizers, 0x30), "Digitizers / Tip Pressure"},
      {make_usage(kDigitizers, 0x32), "Digitizers / In Range"},
      {make_usage(kDigitizers, 0x3C), "Digitizers / Invert"},
      {make_usage(kDigitizers, 0x3D), "Digitizers / X Tilt"},
      {make_usage(kDigitizers, 0x3E), "Digitizers / Y Tilt"},
      {make_usage(kDigitizers, 0x42), "Digitizers / Tip Switch"},
      {make_usage(kDigitizers, 0x43), "Digitizers / Secondary Tip Switch"},
      {make_usage(kDigitizers, 0x44), "Digitizers / Barrel Switch"},
      {make_usage(kDigitizers, 0x45), "Digitizers / Eraser"},
      {make_usage(kDigitizers, 0x5A), "Digitizers / Secondary Barrel Switch"},
  };
  const auto it = names.find(u);
  if (it != names.end()) return it->second;
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x / 0x%04x", usage_page(u), usage_id(u));
  return buf;
}

namespace {

using RoleMap = std::map<Role, FieldLocation>;

/// Where element `i` of a field sits in the wire report, with its ranges in millimetres or
/// degrees where the field's unit says so (HID 1.11 §6.2.2.7); nothing for unusable sizes.
std::optional<FieldLocation> element_location(const ReportDescriptor& d, const ReportField& f, std::uint32_t i,
                                              Role role) {
  if (f.bit_size == 0 || f.bit_size > 32) return std::nullopt;
  FieldLocation loc;
  loc.bit_offset = f.bit_offset + i * f.bit_size + (d.uses_report_ids ? 8 : 0);
  loc.bit_size = f.bit_size;
  loc.logical_min = f.logical_min;
  loc.logical_max = f.logical_max;
  loc.is_signed = f.logical_min < 0;
  const bool has_physical = !(f.physical_min == 0 && f.physical_max == 0);
  const std::int64_t pmin = has_physical ? f.physical_min : f.logical_min;
  const std::int64_t pmax = has_physical ? f.physical_max : f.logical_max;
  if (role == Role::x || role == Role::y) {
    loc.physical_min = field_length_mm(f, pmin);
    loc.physical_max = field_length_mm(f, pmax);
  } else if (role == Role::tilt_x || role == Role::tilt_y) {
    // Tilt without a unit is taken to be in degrees, as every tablet seen so far means it.
    const bool unitless = f.unit == 0;
    loc.physical_min = unitless ? static_cast<double>(pmin) : field_angle_deg(f, pmin);
    loc.physical_max = unitless ? static_cast<double>(pmax) : field_angle_deg(f, pmax);
  }
  return loc;
}

/// The pen roles of every input report, grouped by application collection (touch screens and
/// touch pads report fingers, not pens, and are left out).
std::map<int, Candidate> pen_candidates(const ReportDescriptor& d) {
  std::map<int, Candidate> candidates;
  for (const ReportField& f : d.fields) {
    if (f.kind != ReportKind::input || f.is_constant() || !f.is_variable() || f.application < 0) continue;
    const Usage app = equivalent_usage(d.collections[static_cast<std::size_t>(f.application)].usage);
    if (app == make_usage(kDigitizers, 0x04) || app == make_usage(kDigitizers, 0x05)) continue;
    RoleMap& roles = candidates[f.application].roles[f.report_id];
    for (std::uint32_t i = 0; i < f.count && i < 64; ++i) {
      const auto role = role_of(equivalent_usage(f.usage_at(i)));
      if (!role || roles.count(*role)) continue;
      if (auto loc = element_location(d, f, i, *role)) roles[*role] = *loc;
    }
  }
  return candidates;
}

/// The pen report layout of one report's roles, or nothing when it is not a pen: it needs X, Y
/// and a tip, pressure or in-range (outside the Digitizers page, pressure or in-range: Huion
/// H610 and KYE M406 send their pen as such a "mouse", whose buttons are the tip and barrels).
std::optional<PenReportLayout> report_layout(const ReportDescriptor& d, std::uint8_t rid, const RoleMap& roles,
                                             bool digitizer_app) {
  auto get = [&](Role r) -> std::optional<FieldLocation> {
    const auto it = roles.find(r);
    return it == roles.end() ? std::nullopt : std::optional(it->second);
  };
  PenReportLayout r;
  r.report_id = rid;
  r.uses_report_id = d.uses_report_ids;
  if (const ReportInfo* info = d.find_report(ReportKind::input, rid))
    r.report_bytes = info->wire_bytes(d.uses_report_ids);
  r.x = get(Role::x);
  r.y = get(Role::y);
  r.pressure = get(Role::pressure);
  r.tilt_x = get(Role::tilt_x);
  r.tilt_y = get(Role::tilt_y);
  r.in_range = get(Role::in_range);
  r.tip = get(Role::tip);
  r.barrel = get(Role::barrel);
  r.secondary_barrel = get(Role::secondary_barrel);
  if (!r.secondary_barrel) r.secondary_barrel = get(Role::secondary_tip);  // Huion's second button
  r.invert = get(Role::invert);
  r.eraser = get(Role::eraser);
  if (!digitizer_app) {
    if (!r.tip) r.tip = get(Role::button1);
    if (!r.barrel) r.barrel = get(Role::button2);
    if (!r.secondary_barrel) r.secondary_barrel = get(Role::button3);
  }
  const bool pen_like = digitizer_app ? (r.tip || r.pressure || r.in_range) : (r.pressure || r.in_range);
  if (!(r.x && r.y) || !pen_like) return std::nullopt;
  return r;
}

/// How much an application collection looks like a pen: Pen over Digitizer over other
/// digitizers over pointers; Wacom's vendor page a little less.
int application_rank(Usage declared) {
  const Usage app = equivalent_usage(declared);
  int score = app == make_usage(kDigitizers, 0x02)   ? 100
              : app == make_usage(kDigitizers, 0x01) ? 90
              : usage_page(app) == kDigitizers       ? 80
                                                     : 40;
  if (usage_page(declared) == kWacomDigitizers) score -= 5;
  return score;
}

}  // namespace

Expected<PenLayout> discover_pen(const ReportDescriptor& d) {
  std::vector<PenLayout> built;
  for (const auto& [app_index, c] : pen_candidates(d)) {
    const Usage declared = d.collections[static_cast<std::size_t>(app_index)].usage;
    const bool digitizer_app = usage_page(equivalent_usage(declared)) == kDigitizers;
    PenLayout layout;
    layout.application = usage_name(declared);
    for (const auto& [rid, roles] : c.roles) {
      std::optional<PenReportLayout> r = report_layout(d, rid, roles, digitizer_app);
      if (!r) continue;
      r->source = layout.application + " collection";
      r->rank = application_rank(declared);
      layout.reports.push_back(std::move(*r));
    }
    if (!layout.reports.empty()) built.push_back(std::move(layout));
  }
  if (built.empty())
    return make_error(
        "no pen collection: the descriptor has no application with X, Y and a pen's tip, pressure or in-range usage");
  // Every candidate is kept, best first: devices do not always send the collection that looks
  // best (KYE M406 and Huion H610 declare a Pen but send their pen as a pointer), and the
  // decoder follows the best one that actually arrives.
  std::stable_sort(built.begin(), built.end(), [](const PenLayout& a, const PenLayout& b) {
    return a.reports.front().rank > b.reports.front().rank;
  });
  PenLayout out;
  out.application = built.front().application;
  for (PenLayout& l : built)
    for (auto& r : l.reports) out.reports.push_back(std::move(r));
  return out;
}

}  // namespace inkshape::host
