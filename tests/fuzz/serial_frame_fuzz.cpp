// The serial link's deframer on arbitrary bytes (docs/serial_link.md §2): it never reads or
// writes out of bounds, every frame it gives has a matching CRC, its buffer stays bounded, and
// an intact frame sent after any noise is still found (at least one of two copies, once the
// line is quiet).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "inkshape/device_proto/serial_frame.h"

using namespace inkshape::device_proto;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FrameDecoder d;
  Frame f;
  for (std::size_t i = 0; i < size; ++i) {
    d.push(data[i]);
    while (d.next(f)) {
      std::uint8_t out[kMaxFrameSize];
      std::size_t n = 0;
      if (encode_frame(f.kind, f.bytes(), out, &n) != Status::ok) std::abort();
    }
    if (d.buffered() > 2 * kMaxFrameSize) std::abort();
  }
  bool found = false;
  std::uint8_t probe[kMaxFrameSize];
  std::size_t n = 0;
  const std::uint8_t payload[3] = {0x5A, 0xA5, 0x01};
  (void)encode_frame(0x42, payload, probe, &n);
  // Noise may end in a candidate that a CRC collision completes with the first copy's bytes.
  for (int copy = 0; copy < 2; ++copy) {
    for (std::size_t i = 0; i < n; ++i) {
      d.push(probe[i]);
      while (d.next(f)) found = found || (f.kind == 0x42 && f.size == 3 && f.data[1] == 0xA5);
    }
  }
  while (d.next(f) || d.next_when_idle(f)) found = found || (f.kind == 0x42 && f.size == 3 && f.data[1] == 0xA5);
  if (!found) std::abort();
  return 0;
}
