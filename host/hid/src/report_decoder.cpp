#include "inkshape/host/hid/report_decoder.h"

#include <algorithm>
#include <string>

namespace inkshape::host {

std::int64_t extract_field(std::span<const std::uint8_t> report, const FieldLocation& loc) {
  const std::uint32_t first = loc.bit_offset / 8;
  const std::uint32_t shift = loc.bit_offset % 8;
  std::uint64_t raw = 0;
  const std::uint32_t bytes = (shift + loc.bit_size + 7) / 8;
  for (std::uint32_t i = 0; i < bytes && first + i < report.size(); ++i)
    raw |= static_cast<std::uint64_t>(report[first + i]) << (8 * i);
  raw >>= shift;
  const std::uint64_t mask = loc.bit_size >= 64 ? ~0ull : ((1ull << loc.bit_size) - 1);
  raw &= mask;
  if (loc.is_signed && loc.bit_size > 0 && loc.bit_size < 64 && (raw >> (loc.bit_size - 1)) & 1)
    return static_cast<std::int64_t>(raw | ~mask);
  return static_cast<std::int64_t>(raw);
}

namespace {

std::uint32_t end_bit(const std::optional<FieldLocation>& f) { return f ? f->bit_offset + f->bit_size : 0; }

}  // namespace

ReportDecoder::ReportDecoder(PenLayout layout) : layout_(std::move(layout)) {
  std::fill(std::begin(by_id_), std::end(by_id_), std::int16_t{-1});
  std::fill(std::begin(min_bits_), std::end(min_bits_), 0u);
  for (std::size_t i = 0; i < layout_.reports.size(); ++i) {
    const PenReportLayout& r = layout_.reports[i];
    if (by_id_[r.report_id] >= 0) continue;  // the first layout of an ID wins
    by_id_[r.report_id] = static_cast<std::int16_t>(i);
    std::uint32_t bits = std::max({end_bit(r.x), end_bit(r.y), end_bit(r.pressure), end_bit(r.tilt_x),
                                   end_bit(r.tilt_y), end_bit(r.in_range), end_bit(r.tip), end_bit(r.barrel),
                                   end_bit(r.secondary_barrel), end_bit(r.invert), end_bit(r.eraser)});
    for (const ReportFilter& f : r.skip_if) bits = std::max(bits, (f.byte + 1) * 8);
    min_bits_[r.report_id] = bits;
  }
}

Expected<std::optional<DecodedPenReport>> ReportDecoder::decode(std::span<const std::uint8_t> report) {
  if (report.empty()) return make_error("empty report");
  const bool ids = !layout_.reports.empty() && layout_.reports.front().uses_report_id;
  const std::uint8_t id = ids ? report[0] : 0;
  const std::int16_t index = by_id_[id];
  if (index < 0) return std::optional<DecodedPenReport>{};
  const PenReportLayout& l = layout_.reports[static_cast<std::size_t>(index)];
  if (report.size() * 8 < min_bits_[id])
    return make_error("report " + std::to_string(id) + " has " + std::to_string(report.size()) +
                      " bytes; its layout needs " + std::to_string((min_bits_[id] + 7) / 8));
  for (const ReportFilter& f : l.skip_if)
    if ((report[f.byte] & f.mask) == f.value) return std::optional<DecodedPenReport>{};
  if (l.rank < best_rank_seen_) return std::optional<DecodedPenReport>{};
  best_rank_seen_ = l.rank;

  DecodedPenReport r;
  r.layout_index = static_cast<std::size_t>(index);
  auto flag = [&](const std::optional<FieldLocation>& f) { return f && extract_field(report, *f) != 0; };
  auto value = [&](const std::optional<FieldLocation>& f) -> std::int64_t { return f ? extract_field(report, *f) : 0; };
  if (l.in_range) {
    r.in_range = flag(l.in_range) != l.in_range_inverted;
    r.has_in_range = true;
  }
  r.tip = flag(l.tip);
  r.barrel = flag(l.barrel);
  r.secondary_barrel = flag(l.secondary_barrel);
  r.invert = flag(l.invert);
  r.eraser = flag(l.eraser);
  r.x = value(l.x);
  r.y = value(l.y);
  r.pressure = value(l.pressure);
  r.tilt_x = value(l.tilt_x);
  r.tilt_y = value(l.tilt_y);
  return std::optional<DecodedPenReport>{r};
}

}  // namespace inkshape::host
