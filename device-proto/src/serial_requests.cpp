#include "inkshape/device_proto/serial_requests.h"

#include "inkshape/device_proto/report_descriptor.h"

namespace inkshape::device_proto {
namespace {

void put_le16(std::uint8_t* at, std::size_t v) {
  at[0] = static_cast<std::uint8_t>(v & 0xFF);
  at[1] = static_cast<std::uint8_t>((v >> 8) & 0xFF);
}

Status descriptor_chunk(const Frame& request, std::uint8_t* data, std::size_t* n) {
  if (request.size != 2) return Status::wrong_length;
  const std::size_t offset = static_cast<std::size_t>(request.data[0] | (request.data[1] << 8));
  const std::span<const std::uint8_t> d = report_descriptor();
  if (offset > d.size()) return Status::value_out_of_range;
  const std::size_t count = d.size() - offset < kDescriptorChunk ? d.size() - offset : kDescriptorChunk;
  put_le16(data, d.size());
  put_le16(data + 2, offset);
  for (std::size_t i = 0; i < count; ++i) data[4 + i] = d[offset + i];
  *n = 4 + count;
  return Status::ok;
}

std::size_t identity(const TabletApp& app, std::uint8_t* data) {
  put_le16(data, kVendorId);
  put_le16(data + 2, kProductId);
  put_le16(data + 4, app.firmware_version());
  std::size_t n = 6;
  for (const char* c = kProductName; *c && n < kMaxFrameBody - 1; ++c) data[n++] = static_cast<std::uint8_t>(*c);
  return n;
}

Status answer_data(const Frame& request, TabletApp& app, const LinkStats& stats, std::uint8_t* data, std::size_t* n,
                   LinkAction* action) {
  *n = 0;
  switch (static_cast<FrameKind>(request.kind)) {
    case FrameKind::get_descriptor: return descriptor_chunk(request, data, n);
    case FrameKind::get_feature:
      if (request.size != 1) return Status::wrong_length;
      return app.get_feature(request.data[0], {data, kMaxFrameBody - 1}, n);
    case FrameKind::set_feature: return app.set_feature(request.bytes());
    case FrameKind::start:  // idempotent: a repeated start (its answer was lost) changes nothing
      if (!app.streaming()) *action = LinkAction::started;
      app.set_streaming(true);
      return Status::ok;
    case FrameKind::stop:
      app.set_streaming(false);
      *action = LinkAction::stopped;
      return Status::ok;
    case FrameKind::get_stats: *n = kLinkStatsSize; return encode_link_stats(stats, {data, kLinkStatsSize});
    case FrameKind::get_identity: *n = identity(app, data); return Status::ok;
    default: return Status::unknown_request;
  }
}

}  // namespace

Status encode_link_stats(const LinkStats& s, std::span<std::uint8_t> out) {
  if (out.size() < kLinkStatsSize) return Status::buffer_too_small;
  const std::uint32_t v[7] = {s.reports,    s.dropped,        s.rx_garbage, s.rx_crc_errors,
                              s.work_ticks, s.work_ticks_max, s.clock_hz};
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t b = 0; b < 4; ++b) out[4 * i + b] = static_cast<std::uint8_t>(v[i] >> (8 * b));
  }
  return Status::ok;
}

Status decode_link_stats(std::span<const std::uint8_t> in, LinkStats& out) {
  if (in.size() != kLinkStatsSize) return Status::wrong_length;
  std::uint32_t v[7] = {};
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t b = 0; b < 4; ++b) v[i] |= static_cast<std::uint32_t>(in[4 * i + b]) << (8 * b);
  }
  out = {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
  return Status::ok;
}

Status answer_request(const Frame& request, TabletApp& app, const LinkStats& stats, std::span<std::uint8_t> out,
                      std::size_t* written, LinkAction* action) {
  *action = LinkAction::none;
  std::uint8_t data[kMaxFrameBody - 1];
  std::size_t n = 0;
  const Status s = answer_data(request, app, stats, data, &n, action);
  if (s != Status::ok) {
    const std::uint8_t error[2] = {request.kind, static_cast<std::uint8_t>(s)};
    return encode_frame(static_cast<std::uint8_t>(FrameKind::error), error, out, written);
  }
  return encode_frame(answer_kind(static_cast<FrameKind>(request.kind)), {data, n}, out, written);
}

}  // namespace inkshape::device_proto
