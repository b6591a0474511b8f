#include "inkshape/host/hid/report_descriptor.h"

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
constexpr std::uint32_t kMaxReportSize = 256 * 8;  // bits in one element
constexpr std::uint32_t kMaxReportCount = 16384;
constexpr std::uint32_t kMaxReportBits = 65536 * 8;  // one report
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

namespace {

/// One short item of a descriptor (HID 1.11 §6.2.2.2), with its data read both ways.
struct Item {
  std::size_t at = 0;  // byte offset of the prefix
  std::uint8_t prefix = 0;
  unsigned size = 0, type = 0, tag = 0;
  std::uint32_t u = 0;  // data, unsigned
  std::int64_t s = 0;   // data, sign-extended
};

/// The parser's state between items, split by item type as the Linux kernel's hid-core.c splits
/// hid_parser_main, hid_parser_global and hid_parser_local.
class DescriptorParser {
 public:
  Expected<void> item(const Item& it) {
    switch (it.type) {
      case 0: return main_item(it);
      case 1: return global_item(it);
      case 2: return local_item(it);
      default: return error_at(it.at, "reserved item type in prefix " + hex(it.prefix));
    }
  }
  void skip_long_item() { ++out_.long_items_skipped; }
  Expected<ReportDescriptor> finish();

 private:
  Expected<void> main_item(const Item& it);
  Expected<void> data_field(const Item& it);
  Expected<void> collection(const Item& it);
  Expected<void> global_item(const Item& it);
  Expected<void> local_item(const Item& it);
  ReportField field_from_state(const Item& it, ReportKind kind) const;

  ReportDescriptor out_;
  Globals g_;
  std::vector<Globals> stack_;
  Locals l_;
  std::vector<int> open_;                                  // indices of open collections
  std::map<std::pair<int, int>, std::uint32_t> next_bit_;  // next free bit per (kind, report id)
};

Expected<void> DescriptorParser::main_item(const Item& it) {
  switch (it.tag) {
    case 0x8:
    case 0x9:
    case 0xB: return data_field(it);  // Input, Output, Feature
    case 0xA: return collection(it);
    case 0xC:  // End Collection
      if (open_.empty()) return error_at(it.at, "End Collection without an open collection");
      open_.pop_back();
      l_ = Locals{};
      return Ok{};
    default: return error_at(it.at, "unknown main item tag " + hex(it.tag, 1));
  }
}

ReportField DescriptorParser::field_from_state(const Item& it, ReportKind kind) const {
  ReportField f;
  f.kind = kind;
  f.report_id = g_.report_id;
  f.bit_size = g_.report_size;
  f.count = g_.report_count;
  f.flags = it.u;
  f.logical_min = g_.logical_min;
  f.logical_max = g_.logical_max;
  // Real descriptors write Logical Maximum 255 as the one byte 0xFF (which is -1 signed)
  // after Logical Minimum 0: read the maximum unsigned when it would fall below the minimum.
  if (f.logical_max < f.logical_min && g_.logical_max_size > 0) f.logical_max = g_.logical_max_raw;
  f.physical_min = g_.physical_min;
  f.physical_max = g_.physical_max;
  if (f.physical_max < f.physical_min && g_.physical_max_size > 0) f.physical_max = g_.physical_max_raw;
  f.unit = g_.unit;
  f.unit_exponent = g_.unit_exponent;
  for (const PendingUsage& pu : l_.usages) f.usages.push_back(resolve(pu, g_.usage_page));
  for (const auto& [lo, hi] : l_.ranges) {
    const Usage a = resolve(lo, g_.usage_page);
    const Usage b = resolve(hi, usage_page(a));
    f.usage_min = a;
    f.usage_max = b;
    for (Usage x = a; x <= b && f.usages.size() < kMaxRangeUsages; ++x) f.usages.push_back(x);
  }
  f.collection = open_.empty() ? -1 : open_.back();
  for (auto c = open_.rbegin(); c != open_.rend(); ++c)
    if (out_.collections[static_cast<std::size_t>(*c)].type == 1) {
      f.application = *c;
      break;
    }
  f.byte_offset = it.at;
  return f;
}

Expected<void> DescriptorParser::data_field(const Item& it) {
  const ReportKind kind = it.tag == 0x8 ? ReportKind::input : it.tag == 0x9 ? ReportKind::output : ReportKind::feature;
  if (g_.report_size > kMaxReportSize)
    return error_at(it.at, "Report Size " + std::to_string(g_.report_size) + " is too large");
  if (g_.report_count > kMaxReportCount)
    return error_at(it.at, "Report Count " + std::to_string(g_.report_count) + " is too large");
  ReportField f = field_from_state(it, kind);
  std::uint32_t& bit = next_bit_[{static_cast<int>(kind), g_.report_id}];
  f.bit_offset = bit;
  const std::uint64_t total = static_cast<std::uint64_t>(bit) + static_cast<std::uint64_t>(f.bit_size) * f.count;
  if (total > kMaxReportBits) return error_at(it.at, "report " + std::to_string(g_.report_id) + " grows past 64 KiB");
  bit = static_cast<std::uint32_t>(total);
  out_.fields.push_back(std::move(f));
  l_ = Locals{};
  return Ok{};
}

Expected<void> DescriptorParser::collection(const Item& it) {
  if (open_.size() >= kMaxCollectionDepth) return error_at(it.at, "collections nested too deeply");
  Collection c;
  c.type = static_cast<std::uint8_t>(it.u);
  c.usage = l_.usages.empty() ? (l_.ranges.empty() ? 0 : resolve(l_.ranges.front().first, g_.usage_page))
                              : resolve(l_.usages.front(), g_.usage_page);
  c.parent = open_.empty() ? -1 : open_.back();
  c.byte_offset = it.at;
  out_.collections.push_back(c);
  open_.push_back(static_cast<int>(out_.collections.size() - 1));
  l_ = Locals{};
  return Ok{};
}

Expected<void> DescriptorParser::global_item(const Item& it) {
  const std::uint32_t u = it.u;
  const std::int64_t s = it.s;
  switch (it.tag) {
    case 0x0: g_.usage_page = static_cast<std::uint16_t>(u); break;
    case 0x1: g_.logical_min = s; break;
    case 0x2:
      // Linux hid-core reads the maximum unsigned unless the minimum is negative.
      g_.logical_max = g_.logical_min < 0 ? s : static_cast<std::int64_t>(u);
      g_.logical_max_raw = u;
      g_.logical_max_size = it.size;
      break;
    case 0x3: g_.physical_min = s; break;
    case 0x4:
      g_.physical_max = g_.physical_min < 0 ? s : static_cast<std::int64_t>(u);
      g_.physical_max_raw = u;
      g_.physical_max_size = it.size;
      break;
    case 0x5:
      // HID 1.11 §6.2.2.7: a 4-bit signed nibble; some devices write a whole signed byte.
      g_.unit_exponent =
          (u & ~0xFu) == 0 ? (u >= 8 ? static_cast<int>(u) - 16 : static_cast<int>(u)) : static_cast<int>(s);
      break;
    case 0x6: g_.unit = u; break;
    case 0x7: g_.report_size = u; break;
    case 0x8:
      if (it.size == 0 || u == 0 || u > 255)
        return error_at(it.at, "Report ID " + std::to_string(u) + " is invalid (must be 1..255)");
      g_.report_id = static_cast<std::uint8_t>(u);
      out_.uses_report_ids = true;
      break;
    case 0x9: g_.report_count = u; break;
    case 0xA:
      if (stack_.size() >= kMaxPushDepth) return error_at(it.at, "Push nested too deeply");
      stack_.push_back(g_);
      break;
    case 0xB:
      if (stack_.empty()) return error_at(it.at, "Pop without Push");
      g_ = stack_.back();
      stack_.pop_back();
      break;
    default: return error_at(it.at, "unknown global item tag " + hex(it.tag, 1));
  }
  return Ok{};
}

Expected<void> DescriptorParser::local_item(const Item& it) {
  const PendingUsage pu{it.size == 4 ? it.u : (it.u & 0xFFFF), it.size == 4};
  switch (it.tag) {
    case 0x0:
      if (l_.delimiter_depth > 0) {
        if (l_.delimiter_taken) break;
        l_.delimiter_taken = true;
      }
      l_.usages.push_back(pu);
      break;
    case 0x1:
      l_.min = pu;
      l_.have_min = true;
      break;
    case 0x2:
      if (!l_.have_min) return error_at(it.at, "Usage Maximum without Usage Minimum");
      if (resolve(pu, g_.usage_page) < resolve(l_.min, g_.usage_page))
        return error_at(it.at, "Usage Maximum below Usage Minimum");
      l_.ranges.emplace_back(l_.min, pu);
      l_.have_min = false;
      break;
    case 0xA:  // Delimiter: 1 opens a set, 0 closes it
      if (it.u == 1) {
        ++l_.delimiter_depth;
        l_.delimiter_taken = false;
      } else if (l_.delimiter_depth > 0)
        --l_.delimiter_depth;
      else
        return error_at(it.at, "Delimiter close without open");
      break;
    default: break;  // designators and strings carry nothing a decoder needs
  }
  return Ok{};
}

Expected<ReportDescriptor> DescriptorParser::finish() {
  if (!open_.empty())
    return error_at(out_.collections[static_cast<std::size_t>(open_.back())].byte_offset,
                    "collection opened here is never closed");
  if (out_.fields.empty()) return make_error("report descriptor: declares no Input, Output or Feature items");
  for (const auto& [key, bits] : next_bit_) {
    ReportInfo r;
    r.kind = static_cast<ReportKind>(key.first);
    r.report_id = static_cast<std::uint8_t>(key.second);
    r.bits = bits;
    out_.reports.push_back(r);
  }
  return std::move(out_);
}

}  // namespace

Expected<ReportDescriptor> parse_report_descriptor(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return make_error("report descriptor: empty");
  DescriptorParser parser;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    Item it;
    it.at = pos;
    it.prefix = bytes[pos++];
    if (it.prefix == 0xFE) {  // long item: bDataSize, bLongItemTag, data (HID 1.11 §6.2.2.3)
      if (pos + 2 > bytes.size()) return error_at(it.at, "truncated long item");
      const std::size_t n = bytes[pos];
      pos += 2;
      if (pos + n > bytes.size()) return error_at(it.at, "long item data runs past the end");
      pos += n;
      parser.skip_long_item();
      continue;
    }
    it.size = (it.prefix & 3) == 3 ? 4 : (it.prefix & 3);
    it.type = (it.prefix >> 2) & 3;
    it.tag = it.prefix >> 4;
    if (pos + it.size > bytes.size())
      return error_at(it.at, "item " + hex(it.prefix) + " needs " + std::to_string(it.size) +
                                 " data bytes but the descriptor ends");
    for (unsigned i = 0; i < it.size; ++i) it.u |= static_cast<std::uint32_t>(bytes[pos + i]) << (8 * i);
    it.s = sign_extend(it.u, it.size);
    pos += it.size;
    if (auto r = parser.item(it); !r) return r.error();
  }
  return parser.finish();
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
    if (c == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != ',' && text[j] != '#')
      ++j;
    std::string_view tok = text.substr(i, j - i);
    if (tok.size() > 2 && tok[0] == '0' && (tok[1] == 'x' || tok[1] == 'X')) tok.remove_prefix(2);
    if (tok.size() % 2 != 0)
      return make_error("hex bytes: odd number of digits in \"" + std::string(text.substr(i, j - i)) + "\" on line " +
                        std::to_string(line));
    for (std::size_t k = 0; k < tok.size(); k += 2) {
      const int hi = hexval(tok[k]), lo = hexval(tok[k + 1]);
      if (hi < 0 || lo < 0)
        return make_error("hex bytes: \"" + std::string(text.substr(i, j - i)) + "\" is not hex on line " +
                          std::to_string(line));
      out.push_back(static_cast<std::uint8_t>(hi << 4 | lo));
    }
    i = j;
  }
  return out;
}

}  // namespace inkshape::host
