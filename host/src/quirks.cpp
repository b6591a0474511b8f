#include "inkshape/host/quirks.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace inkshape::host {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool parse_int(std::string_view s, std::int64_t& out) {
  s = trim(s);
  if (s.empty()) return false;
  bool neg = false;
  if (s.front() == '-') { neg = true; s.remove_prefix(1); }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) { base = 16; s.remove_prefix(2); }
  if (s.empty() || s.size() > 16) return false;
  std::int64_t v = 0;
  for (char c : s) {
    int d;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (base == 16 && std::isxdigit(static_cast<unsigned char>(c))) d = std::tolower(c) - 'a' + 10;
    else return false;
    v = v * base + d;
  }
  out = neg ? -v : v;
  return true;
}

bool parse_double(std::string_view s, double& out) {
  const std::string str(trim(s));
  if (str.empty()) return false;
  char* end = nullptr;
  out = std::strtod(str.c_str(), &end);
  return end == str.c_str() + str.size();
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

// "B.b" (one bit: byte B, bit b) or "B:SIZE[s][:MIN:MAX]"; byte offsets count the report ID byte.
bool parse_field(std::string_view spec, FieldLocation& f, std::string& why) {
  std::int64_t byte = 0, bit = 0;
  if (spec.find(':') == std::string_view::npos) {
    const auto parts = split(spec, '.');
    if (parts.size() != 2 || !parse_int(parts[0], byte) || !parse_int(parts[1], bit) || bit < 0 || bit > 7 || byte < 0) {
      why = "expected BYTE.BIT for a one-bit field";
      return false;
    }
    f.bit_offset = static_cast<std::uint32_t>(byte * 8 + bit);
    f.bit_size = 1;
    f.logical_min = 0;
    f.logical_max = 1;
    return true;
  }
  const auto parts = split(spec, ':');
  if (parts.size() != 2 && parts.size() != 4) {
    why = "expected BYTE:BITS[s][:MIN:MAX]";
    return false;
  }
  std::string_view size = trim(parts[1]);
  f.is_signed = !size.empty() && size.back() == 's';
  if (f.is_signed) size.remove_suffix(1);
  std::int64_t bits = 0;
  if (!parse_int(parts[0], byte) || byte < 0 || !parse_int(size, bits) || bits < 1 || bits > 32) {
    why = "bad byte offset or bit size (1..32)";
    return false;
  }
  f.bit_offset = static_cast<std::uint32_t>(byte * 8);
  f.bit_size = static_cast<std::uint32_t>(bits);
  if (parts.size() == 4) {
    if (!parse_int(parts[2], f.logical_min) || !parse_int(parts[3], f.logical_max) || f.logical_max <= f.logical_min) {
      why = "bad MIN:MAX range";
      return false;
    }
  } else {
    f.logical_min = f.is_signed ? -(std::int64_t{1} << (bits - 1)) : 0;
    f.logical_max = f.is_signed ? (std::int64_t{1} << (bits - 1)) - 1 : (std::int64_t{1} << bits) - 1;
  }
  return true;
}

bool parse_layout(std::string_view value, PenReportLayout& l, std::string& why) {
  std::istringstream in{std::string(value)};
  std::string tok;
  bool have_id = false;
  while (in >> tok) {
    const std::size_t eq = tok.find('=');
    if (eq == std::string::npos) { why = "\"" + tok + "\" is not key=value"; return false; }
    const std::string key = tok.substr(0, eq);
    const std::string_view v = std::string_view(tok).substr(eq + 1);
    std::int64_t n = 0;
    if (key == "id") {
      if (!parse_int(v, n) || n < 0 || n > 255) { why = "id must be 0..255"; return false; }
      l.report_id = static_cast<std::uint8_t>(n);
      l.uses_report_id = n != 0;
      have_id = true;
    } else if (key == "bytes") {
      if (!parse_int(v, n) || n < 1 || n > 4096) { why = "bytes must be 1..4096"; return false; }
      l.report_bytes = static_cast<std::size_t>(n);
    } else if (key == "in_range_inverted") {
      l.in_range_inverted = v == "1";
    } else if (key == "skip_if") {
      const auto parts = split(v, ':');
      std::int64_t b = 0, m = 0, val = 0;
      if (parts.size() != 3 || !parse_int(parts[0], b) || !parse_int(parts[1], m) || !parse_int(parts[2], val) ||
          b < 0 || m < 0 || m > 255 || val < 0 || val > 255) {
        why = "skip_if needs BYTE:MASK:VALUE";
        return false;
      }
      l.skip_if.push_back({static_cast<std::uint32_t>(b), static_cast<std::uint8_t>(m), static_cast<std::uint8_t>(val)});
    } else {
      std::optional<FieldLocation>* slot = key == "x" ? &l.x : key == "y" ? &l.y : key == "pressure" ? &l.pressure
          : key == "tilt_x" ? &l.tilt_x : key == "tilt_y" ? &l.tilt_y : key == "in_range" ? &l.in_range
          : key == "tip" ? &l.tip : key == "barrel" ? &l.barrel : key == "secondary_barrel" ? &l.secondary_barrel
          : key == "invert" ? &l.invert : key == "eraser" ? &l.eraser : nullptr;
      if (!slot) { why = "unknown layout key \"" + key + "\""; return false; }
      FieldLocation f;
      if (!parse_field(v, f, why)) { why = key + ": " + why; return false; }
      *slot = f;
    }
  }
  if (!have_id) { why = "ReportLayout needs id=N (0 for reports without an ID)"; return false; }
  if (!l.x || !l.y) { why = "ReportLayout needs x and y"; return false; }
  return true;
}

}  // namespace

Expected<std::vector<Quirk>> parse_quirks(std::string_view text, std::string_view filename) {
  std::vector<Quirk> out;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  auto err = [&](const std::string& what) {
    return make_error(std::string(filename) + ":" + std::to_string(line_no) + ": " + what);
  };
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') {
      if (end == text.size()) break;
      continue;
    }
    if (line.front() == '[') {
      if (line.back() != ']') return err("section header must end with ']'");
      Quirk q;
      q.name = std::string(line.substr(1, line.size() - 2));
      q.origin = std::string(filename) + ":" + std::to_string(line_no);
      out.push_back(std::move(q));
    } else {
      if (out.empty()) return err("key outside a [section]");
      const std::size_t eq = line.find('=');
      if (eq == std::string_view::npos) return err("expected Key=Value");
      const std::string key(trim(line.substr(0, eq)));
      const std::string_view value = trim(line.substr(eq + 1));
      Quirk& q = out.back();
      std::int64_t n = 0;
      if (key == "MatchVidPid") {
        const auto parts = split(value, ':');
        std::int64_t v = 0, p = 0;
        if (parts.size() != 2 || !parse_int("0x" + std::string(trim(parts[0])), v) ||
            !parse_int("0x" + std::string(trim(parts[1])), p) || v > 0xFFFF || p > 0xFFFF)
          return err("MatchVidPid needs VVVV:PPPP in hex");
        q.vendor_id = static_cast<std::uint16_t>(v);
        q.product_id = static_cast<std::uint16_t>(p);
      } else if (key == "MatchUsagePage") {
        if (!parse_int(value, n) || n < 0 || n > 0xFFFF) return err("MatchUsagePage needs a 16-bit page");
        q.usage_page = static_cast<std::uint16_t>(n);
      } else if (key == "MatchName") {
        q.name_contains = std::string(value);
      } else if (key == "ReplaceDescriptor") {
        auto bytes = parse_hex_bytes(value);
        if (!bytes) return err(bytes.error().message);
        q.descriptor = std::move(*bytes);
      } else if (key == "ReportLayout") {
        PenReportLayout l;
        std::string why;
        if (!parse_layout(value, l, why)) return err(why);
        l.source = "quirk \"" + q.name + "\"";
        q.layout = std::move(l);
      } else if (key == "PhysicalSize") {
        const std::size_t x = value.find('x');
        double w = 0, h = 0;
        if (x == std::string_view::npos || !parse_double(value.substr(0, x), w) ||
            !parse_double(value.substr(x + 1), h) || w <= 0 || h <= 0)
          return err("PhysicalSize needs WIDTHxHEIGHT in millimetres");
        q.width_mm = w;
        q.height_mm = h;
      } else if (key == "PressureOffset") {
        if (!parse_int(value, n) || n < 0) return err("PressureOffset needs a non-negative integer");
        q.pressure_offset = n;
      } else if (key == "PressureMax") {
        if (!parse_int(value, n) || n < 1) return err("PressureMax needs a positive integer");
        q.pressure_max = n;
      } else if (key == "PressureThresholds") {
        const auto parts = split(value, ':');
        double d = 0, u = 0;
        if (parts.size() != 2 || !parse_double(parts[0], d) || !parse_double(parts[1], u) || u >= d || u < 0 || d > 1)
          return err("PressureThresholds needs DOWN:UP fractions with 0 <= UP < DOWN <= 1");
        q.contact_down = d;
        q.contact_up = u;
      } else if (key == "TiltRange") {
        const auto parts = split(value, ':');
        double lo = 0, hi = 0;
        if (parts.size() != 2 || !parse_double(parts[0], lo) || !parse_double(parts[1], hi) || hi <= lo)
          return err("TiltRange needs MIN:MAX degrees");
        q.tilt_min = lo;
        q.tilt_max = hi;
      } else if (key == "SwapAxes" || key == "InvertX" || key == "InvertY") {
        if (value != "0" && value != "1") return err(key + " needs 0 or 1");
        (key == "SwapAxes" ? q.swap_axes : key == "InvertX" ? q.invert_x : q.invert_y) = value == "1";
      } else if (key == "UclogicInit") {
        if (value == "v1") q.uclogic = UclogicInit::v1;
        else if (value == "v2") q.uclogic = UclogicInit::v2;
        else if (value == "none") q.uclogic = UclogicInit::none;
        else return err("UclogicInit needs v1, v2 or none");
      } else {
        return err("unknown key \"" + key + "\"");
      }
    }
    if (end == text.size()) break;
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
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    if (!in) return make_error("cannot read " + p.string());
    auto qs = parse_quirks(ss.str(), p.filename().string());
    if (!qs) return qs.error();
    for (Quirk& q : *qs) all.push_back(std::move(q));
  }
  return all;
}

std::vector<const Quirk*> match_quirks(const std::vector<Quirk>& quirks, const DeviceInfo& d) {
  std::optional<std::uint16_t> page;
  if (auto parsed = parse_report_descriptor(d.report_descriptor)) {
    for (const Collection& c : parsed->collections)
      if (c.type == 1) { page = usage_page(c.usage); break; }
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
    if (q.width_mm && r.x) { r.x->physical_min = 0.0; r.x->physical_max = *q.width_mm; }
    if (q.height_mm && r.y) { r.y->physical_min = 0.0; r.y->physical_max = *q.height_mm; }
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
  if (q.contact_down) { c.contact_down = *q.contact_down; c.contact_up = *q.contact_up; }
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
