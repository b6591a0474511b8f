#include "inkshape/device_proto/serial_frame.h"

namespace inkshape::device_proto {
namespace {

// The byte-at-a-time table of the polynomial, built at compile time (512 bytes of flash): a byte
// costs a lookup instead of eight shifts, which halves the firmware's work per report.
struct CrcTable {
  std::uint16_t v[256] = {};
  constexpr CrcTable() {
    for (unsigned i = 0; i < 256; ++i) {
      auto crc = static_cast<std::uint16_t>(i << 8);
      for (int bit = 0; bit < 8; ++bit)
        crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
      v[i] = crc;
    }
  }
};
constexpr CrcTable kCrcTable;

}  // namespace

std::uint16_t crc16_ccitt(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (const std::uint8_t b : bytes)
    crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTable.v[((crc >> 8) ^ b) & 0xFF]);
  return crc;
}

Status encode_frame(std::uint8_t kind, std::span<const std::uint8_t> data, std::span<std::uint8_t> out,
                    std::size_t* written) {
  *written = 0;
  if (data.size() + 1 > kMaxFrameBody) return Status::wrong_length;
  const std::size_t size = data.size() + 5;
  if (out.size() < size) return Status::buffer_too_small;
  out[0] = kFrameStart;
  out[1] = static_cast<std::uint8_t>(data.size() + 1);
  out[2] = kind;
  for (std::size_t i = 0; i < data.size(); ++i) out[3 + i] = data[i];
  const std::uint16_t crc = crc16_ccitt(out.subspan(1, data.size() + 2));
  out[size - 2] = static_cast<std::uint8_t>(crc & 0xFF);
  out[size - 1] = static_cast<std::uint8_t>(crc >> 8);
  *written = size;
  return Status::ok;
}

void FrameDecoder::push(std::uint8_t byte) {
  if (size_ == sizeof(buf_)) {  // a caller that does not drain: keep the newest bytes
    drop(1);
    ++errors_.garbage_bytes;
  }
  buf_[size_++] = byte;
}

bool FrameDecoder::take(Frame& out, bool idle) {
  for (;;) {
    std::size_t skip = 0;
    while (skip < size_ && buf_[skip] != kFrameStart) ++skip;
    errors_.garbage_bytes += static_cast<std::uint32_t>(skip);
    drop(skip);
    if (size_ < 2) {
      if (idle && size_ == 1) {
        ++errors_.bad_lengths;
        drop(1);
      }
      return false;
    }
    const std::size_t body = buf_[1];
    if (body == 0 || body > kMaxFrameBody) {
      ++errors_.bad_lengths;
      drop(1);
      continue;
    }
    if (size_ < body + 4) {
      if (!idle) return false;
      ++errors_.bad_lengths;  // cut short: it never completed
      drop(1);
      continue;
    }
    const std::uint16_t want = static_cast<std::uint16_t>(buf_[body + 2] | (buf_[body + 3] << 8));
    if (crc16_ccitt({buf_ + 1, body + 1}) != want) {
      ++errors_.crc_errors;
      drop(1);
      continue;
    }
    out.kind = buf_[2];
    out.size = static_cast<std::uint8_t>(body - 1);
    for (std::size_t i = 0; i + 1 < body; ++i) out.data[i] = buf_[3 + i];
    ++errors_.frames;
    drop(body + 4);
    return true;
  }
}

void FrameDecoder::drop(std::size_t n) {
  for (std::size_t i = n; i < size_; ++i) buf_[i - n] = buf_[i];
  size_ -= n;
}

}  // namespace inkshape::device_proto
