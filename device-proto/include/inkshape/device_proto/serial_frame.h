#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/status.h"

namespace inkshape::device_proto {

/// What a serial frame carries (docs/serial_link.md). Requests go host to tablet; the tablet
/// answers each with the kind | 0x80, or with `error`.
enum class FrameKind : std::uint8_t {
  input_report = 0x01,    // tablet -> host: one HID input report, report ID first
  get_descriptor = 0x02,  // host: u16 offset; answer: u16 total, u16 offset, bytes
  get_feature = 0x03,     // host: report ID; answer: the feature report, report ID first
  set_feature = 0x04,     // host: the feature report; answer: empty
  start = 0x05,           // host: the link is configured, stream input reports; answer: empty
  stop = 0x06,            // host: stop streaming; answer: empty
  get_stats = 0x07,       // host: empty; answer: LinkStats (serial_requests.h)
  get_identity = 0x08,    // host: empty; answer: u16 vendor, u16 product, u16 version, name
  error = 0x7F,           // tablet: u8 request kind, u8 Status
};

/// The answer's kind for a request kind.
constexpr std::uint8_t answer_kind(FrameKind request) { return static_cast<std::uint8_t>(request) | 0x80; }

inline constexpr std::uint8_t kFrameStart = 0xA5;
/// Largest body (kind byte + data); a length byte above it is line noise.
inline constexpr std::size_t kMaxFrameBody = 65;
/// start + length + body + CRC-16.
inline constexpr std::size_t kMaxFrameSize = kMaxFrameBody + 4;

/// CRC-16/CCITT-FALSE (polynomial 0x1021, initial 0xFFFF, no reflection): `crc` continues a
/// previous run, so a frame's CRC covers its length byte and body without copying them together.
std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

/// Writes one frame: start byte, length (1 + data size), kind, data, CRC-16 (little-endian) over
/// length, kind and data. `*written` is the frame's size on Status::ok.
Status encode_frame(std::uint8_t kind, std::span<const std::uint8_t> data, std::span<std::uint8_t> out,
                    std::size_t* written);

/// One frame as received.
struct Frame {
  std::uint8_t kind = 0;
  std::uint8_t size = 0;  // data bytes
  std::uint8_t data[kMaxFrameBody - 1] = {};

  std::span<const std::uint8_t> bytes() const { return {data, size}; }
};

/// What a FrameDecoder has thrown away, for the link's health counters.
struct FrameErrors {
  std::uint32_t garbage_bytes = 0;  // bytes outside any frame, skipped looking for a start byte
  std::uint32_t bad_lengths = 0;    // start bytes followed by an impossible length
  std::uint32_t crc_errors = 0;     // frames whose CRC did not match
  std::uint32_t frames = 0;         // frames accepted
};

/// Splits a byte stream into frames, resynchronizing after garbage, lost bytes and bit errors:
/// a candidate frame that fails (impossible length, wrong CRC) costs only its start byte, and the
/// search for the next start byte resumes right after it. So a frame that arrives intact is found
/// even when it follows a damaged one at once: the link recovers within one frame.
class FrameDecoder {
 public:
  /// Feeds one received byte. Call next() until it returns false after each push.
  void push(std::uint8_t byte);
  /// Takes the next complete, valid frame out of what was pushed.
  bool next(Frame& out) { return take(out, false); }
  /// The same once the line has gone quiet: a candidate still incomplete then was noise (a false
  /// start byte with a long length), and costs only its start byte, so the frames behind it are
  /// not held back until more bytes come.
  bool next_when_idle(Frame& out) { return take(out, true); }
  /// Bytes pushed and not yet taken as a frame or skipped.
  std::size_t buffered() const { return size_; }
  const FrameErrors& errors() const { return errors_; }

 private:
  bool take(Frame& out, bool idle);
  void drop(std::size_t n);

  std::uint8_t buf_[2 * kMaxFrameSize] = {};
  std::size_t size_ = 0;
  FrameErrors errors_;
};

}  // namespace inkshape::device_proto
