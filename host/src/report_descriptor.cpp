#include "inkshape/host/report_descriptor.h"

#include <array>
#include <cctype>
#include <map>
#include <string>

namespace inkshape::host {
namespace {

// Limits that no real descriptor comes near, so that garbage cannot make the parser allocate
// without bound (the largest descriptor in our corpus has 55 report IDs and 513-byte reports).
constexpr std::size_t kMaxPushDepth = 32;
constexpr std::size_t kMaxCollectionDepth = 64;
constexpr std::uint32_t kMaxReportSize = 256 * 8;     // bits in one element
constexpr std::uint32_t kMaxReportCount = 16384;
constexpr std::uint32_t kMaxReportBits = 65536 * 8;   // one report
constexpr std::size_t kMaxRangeUsages = 4096;

struct Globals {
  std::uint16_t usage_page = 0;
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 0;
  std::uint32_t logical_max_raw = 0;
  unsigned logical_max_size = 0;
  std::int64_t physical_min = 0;
  std::int64_t physical_max = 0;
  std::uint32_t physical_max_raw = 0;
  unsigned physical_max_size = 0;
  int unit_exponent = 0;
  std::uint32_t unit = 0;
  std::uint32_t report_size = 0;
  std::uint32_t report_count = 0;
  std::uint8_t report_id = 0;
};

struct PendingUsage {
  std::uint32_t value;
  bool extended;  // four-byte item: page in the high half
};

struct Locals {
  std::vector<PendingUsage> usages;
  std::vector<std::pair<PendingUsage, PendingUsage>> ranges;
  bool have_min = false;
  PendingUsage min{0, false};
  int delimiter_depth = 0;
  bool delimiter_taken = false;  // inside a delimiter set only the first usage counts
};

std::int64_t sign_extend(std::uint32_t v, unsigned size) {
  switch (size) {
    case 1: return static_cast<std::int8_t>(v);
    case 2: return static_cast<std::int16_t>(v);
    case 4: return static_cast<std::int32_t>(v);
    default: return 0;
  }
}

std::string hex(unsigned v, int width = 2) {
  static const char* digits = "0123456789abcdef";
  std::string s(static_cast<std::size_t>(width), '0');
  for (int i = width - 1; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = digits[v & 0xF];
  return "0x" + s;
}

Error error_at(std::size_t offset, const std::string& what) {
  return make_error("report descriptor: " + what + " at byte " + std::to_string(offset));
}

Usage resolve(PendingUsage u, std::uint16_t page) {
  return u.extended ? u.value : make_usage(page, static_cast<std::uint16_t>(u.value));
}

}  // namespace

const ReportInfo* ReportDescriptor::find_report(ReportKind kind, std::uint8_t id) const {
  for (const ReportInfo& r : reports)
    if (r.kind == kind && r.report_id == id) return &r;
  return nullptr;
}

Expected<ReportDescriptor> parse_report_descriptor(std::span<const std::uint8_t> bytes) {
  ReportDescriptor out;
  if (bytes.empty()) return make_error("report descriptor: empty");
  Globals g;
  std::vector<Globals> stack;
  Locals l;
  std::vector<int> open;  // indices of open collections
  // Next free bit per (kind, report id).
  std::map<std::pair<int, int>, std::uint32_t> next_bit;

  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t at = pos;
    const std::uint8_t prefix = bytes[pos++];
    if (prefix == 0xFE) {  // long item: bDataSize, bLongItemTag, data (HID 1.11 §6.2.2.3)
      if (pos + 2 > bytes.size()) return error_at(at, "truncated long item");
      const std::size_t n = bytes[pos];
      pos += 2;
      if (pos + n > bytes.size()) return error_at(at, "long item data runs past the end");
      pos += n;
      ++out.long_items_skipped;
      continue;
    }
    const unsigned size = (prefix & 3) == 3 ? 4 : (prefix & 3);
    const unsigned type = (prefix >> 2) & 3;
    const unsigned tag = prefix >> 4;
    if (pos + size > bytes.size())
      return error_at(at, "item " + hex(prefix) + " needs " + std::to_string(size) +
                              " data bytes but the descriptor ends");
    std::uint32_t u = 0;
    for (unsigned i = 0; i < size; ++i) u |= static_cast<std::uint32_t>(bytes[pos + i]) << (8 * i);
    const std::int64_t s = sign_extend(u, size);
    pos += size;

    if (type == 0) {  // main
      switch (tag) {
        case 0x8: case 0x9: case 0xB: {  // Input, Output, Feature
          const ReportKind kind = tag == 0x8 ? ReportKind::input
                                  : tag == 0x9 ? ReportKind::output : ReportKind::feature;
          if (g.report_size > kMaxReportSize)
            return error_at(at, "Report Size " + std::to_string(g.report_size) + " is too large");
          if (g.report_count > kMaxReportCount)
            return error_at(at, "Report Count " + std::to_string(g.report_count) + " is too large");
          ReportField f;
          f.kind = kind;
          f.report_id = g.report_id;
          f.bit_size = g.report_size;
          f.count = g.report_count;
          f.flags = u;
          f.logical_min = g.logical_min;
          f.logical_max = g.logical_max;
          // Real descriptors write Logical Maximum 255 as the one byte 0xFF (which is -1 signed)
          // after Logical Minimum 0: read the maximum unsigned when it would fall below the minimum.
          if (f.logical_max < f.logical_min && g.logical_max_size > 0) f.logical_max = g.logical_max_raw;
          f.physical_min = g.physical_min;
          f.physical_max = g.physical_max;
          if (f.physical_max < f.physical_min && g.physical_max_size > 0) f.physical_max = g.physical_max_raw;
          f.unit = g.unit;
          f.unit_exponent = g.unit_exponent;
          for (const PendingUsage& pu : l.usages) f.usages.push_back(resolve(pu, g.usage_page));
          for (const auto& [lo, hi] : l.ranges) {
            const Usage a = resolve(lo, g.usage_page);
            const Usage b = resolve(hi, usage_page(a));
            f.usage_min = a;
            f.usage_max = b;
            for (Usage x = a; x <= b && f.usages.size() < kMaxRangeUsages; ++x) f.usages.push_back(x);
          }
          f.collection = open.empty() ? -1 : open.back();
          for (auto it = open.rbegin(); it != open.rend(); ++it)
            if (out.collections[static_cast<std::size_t>(*it)].type == 1) { f.application = *it; break; }
          f.byte_offset = at;
          std::uint32_t& bit = next_bit[{static_cast<int>(kind), g.report_id}];
          f.bit_offset = bit;
          const std::uint64_t total = static_cast<std::uint64_t>(bit) +
                                      static_cast<std::uint64_t>(f.bit_size) * f.count;
          if (total > kMaxReportBits) return error_at(at, "report " + std::to_string(g.report_id) + " grows past 64 KiB");
          bit = static_cast<std::uint32_t>(total);
          out.fields.push_back(std::move(f));
          l = Locals{};
          break;
        }
        case 0xA: {  // Collection
          if (open.size() >= kMaxCollectionDepth) return error_at(at, "collections nested too deeply");
          Collection c;
          c.type = static_cast<std::uint8_t>(u);
          c.usage = l.usages.empty() ? (l.ranges.empty() ? 0 : resolve(l.ranges.front().first, g.usage_page))
                                     : resolve(l.usages.front(), g.usage_page);
          c.parent = open.empty() ? -1 : open.back();
          c.byte_offset = at;
          out.collections.push_back(c);
          open.push_back(static_cast<int>(out.collections.size() - 1));
          l = Locals{};
          break;
        }
        case 0xC:  // End Collection
          if (open.empty()) return error_at(at, "End Collection without an open collection");
          open.pop_back();
          l = Locals{};
          break;
        default:
          return error_at(at, "unknown main item tag " + hex(tag, 1));
      }
    } else if (type == 1) {  // global
      switch (tag) {
        case 0x0: g.usage_page = static_cast<std::uint16_t>(u); break;
        case 0x1: g.logical_min = s; break;
        case 0x2:
          // Linux hid-core reads the maximum unsigned unless the minimum is negative.
          g.logical_max = g.logical_min < 0 ? s : static_cast<std::int64_t>(u);
          g.logical_max_raw = u;
          g.logical_max_size = size;
          break;
        case 0x3: g.physical_min = s; break;
        case 0x4:
          g.physical_max = g.physical_min < 0 ? s : static_cast<std::int64_t>(u);
          g.physical_max_raw = u;
          g.physical_max_size = size;
          break;
        case 0x5:
          // HID 1.11 §6.2.2.7: a 4-bit signed nibble; some devices write a whole signed byte.
          g.unit_exponent = (u & ~0xFu) == 0 ? (u >= 8 ? static_cast<int>(u) - 16 : static_cast<int>(u))
                                             : static_cast<int>(s);
          break;
        case 0x6: g.unit = u; break;
        case 0x7: g.report_size = u; break;
        case 0x8:
          if (size == 0 || u == 0 || u > 255)
            return error_at(at, "Report ID " + std::to_string(u) + " is invalid (must be 1..255)");
          g.report_id = static_cast<std::uint8_t>(u);
          out.uses_report_ids = true;
          break;
        case 0x9: g.report_count = u; break;
        case 0xA:
          if (stack.size() >= kMaxPushDepth) return error_at(at, "Push nested too deeply");
          stack.push_back(g);
          break;
        case 0xB:
          if (stack.empty()) return error_at(at, "Pop without Push");
          g = stack.back();
          stack.pop_back();
          break;
        default:
          return error_at(at, "unknown global item tag " + hex(tag, 1));
      }
    } else if (type == 2) {  // local
      const PendingUsage pu{size == 4 ? u : (u & 0xFFFF), size == 4};
      switch (tag) {
        case 0x0:
          if (l.delimiter_depth > 0) {
            if (l.delimiter_taken) break;
            l.delimiter_taken = true;
          }
          l.usages.push_back(pu);
          break;
        case 0x1: l.min = pu; l.have_min = true; break;
        case 0x2:
          if (!l.have_min) return error_at(at, "Usage Maximum without Usage Minimum");
          if (resolve(pu, g.usage_page) < resolve(l.min, g.usage_page))
            return error_at(at, "Usage Maximum below Usage Minimum");
          l.ranges.emplace_back(l.min, pu);
          l.have_min = false;
          break;
        case 0xA:  // Delimiter: 1 opens a set, 0 closes it
          if (u == 1) { ++l.delimiter_depth; l.delimiter_taken = false; }
          else if (l.delimiter_depth > 0) --l.delimiter_depth;
          else return error_at(at, "Delimiter close without open");
          break;
        default: break;  // designators and strings carry nothing a decoder needs
      }
    } else {
      return error_at(at, "reserved item type in prefix " + hex(prefix));
    }
  }
  if (!open.empty())
    return error_at(out.collections[static_cast<std::size_t>(open.back())].byte_offset,
                    "collection opened here is never closed");
  if (out.fields.empty()) return make_error("report descriptor: declares no Input, Output or Feature items");
  for (const auto& [key, bits] : next_bit) {
    ReportInfo r;
    r.kind = static_cast<ReportKind>(key.first);
    r.report_id = static_cast<std::uint8_t>(key.second);
    r.bits = bits;
    out.reports.push_back(r);
  }
  return out;
}

Expected<std::vector<std::uint8_t>> parse_hex_bytes(std::string_view text) {
  std::vector<std::uint8_t> out;
  std::size_t line = 1;
  std::size_t i = 0;
  auto hexval = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (c == '#') { while (i < text.size() && text[i] != '\n') ++i; continue; }
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') { ++i; continue; }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != ',' && text[j] != '#') ++j;
    std::string_view tok = text.substr(i, j - i);
    if (tok.size() > 2 && tok[0] == '0' && (tok[1] == 'x' || tok[1] == 'X')) tok.remove_prefix(2);
    if (tok.size() % 2 != 0)
      return make_error("hex bytes: odd number of digits in \"" + std::string(text.substr(i, j - i)) + "\" on line " + std::to_string(line));
    for (std::size_t k = 0; k < tok.size(); k += 2) {
      const int hi = hexval(tok[k]), lo = hexval(tok[k + 1]);
      if (hi < 0 || lo < 0)
        return make_error("hex bytes: \"" + std::string(text.substr(i, j - i)) + "\" is not hex on line " + std::to_string(line));
      out.push_back(static_cast<std::uint8_t>(hi << 4 | lo));
    }
    i = j;
  }
  return out;
}

}  // namespace inkshape::host
