#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/serial_frame.h"
#include "inkshape/device_proto/status.h"
#include "inkshape/device_proto/tablet_app.h"

namespace inkshape::device_proto {

/// Descriptor bytes per get_descriptor answer: a descriptor of any size arrives in chunks that
/// each fit one frame (docs/serial_link.md).
inline constexpr std::size_t kDescriptorChunk = 48;

/// The tablet's own account of its link and its work, for the host's get_stats request.
struct LinkStats {
  std::uint32_t reports = 0;         // input reports framed and queued
  std::uint32_t dropped = 0;         // reports lost to a full transmit buffer
  std::uint32_t rx_garbage = 0;      // host bytes outside frames
  std::uint32_t rx_crc_errors = 0;   // host frames with a bad CRC or length
  std::uint32_t work_ticks = 0;      // report work (scan, sample, frame, send), summed, in clock ticks
  std::uint32_t work_ticks_max = 0;  // the longest report-rate timer handler
  std::uint32_t clock_hz = 0;        // the clock work_ticks counts
};
inline constexpr std::size_t kLinkStatsSize = 7 * 4;

Status encode_link_stats(const LinkStats& s, std::span<std::uint8_t> out);
Status decode_link_stats(std::span<const std::uint8_t> in, LinkStats& out);

/// What a request asks the board to do besides answering.
enum class LinkAction { none, started, stopped };

/// Answers one request frame from the host, the tablet's side of docs/serial_link.md: the
/// descriptor in chunks, feature reports through the app, start and stop of the stream, stats.
/// `*written` is the answer frame's size (an `error` frame for a request that fails).
Status answer_request(const Frame& request, TabletApp& app, const LinkStats& stats, std::span<std::uint8_t> out,
                      std::size_t* written, LinkAction* action);

}  // namespace inkshape::device_proto
