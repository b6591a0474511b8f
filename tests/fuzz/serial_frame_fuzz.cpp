// The serial link on arbitrary bytes, both ways (docs/serial_link.md): the deframer never reads
// or writes out of bounds, every frame it gives has a matching CRC, its buffer stays bounded, and
// an intact frame sent after any noise is still found (one of as many copies as outlast the
// longest frame, once the line is quiet). Each frame is also a request to the tablet's side
// (answer_request, whose answer must itself be a frame that decodes) and an answer to the host's
// (the stats and capabilities readers).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "inkshape/device_proto/capabilities_report.h"
#include "inkshape/device_proto/serial_frame.h"
#include "inkshape/device_proto/serial_requests.h"

using namespace inkshape::device_proto;

namespace {

/// The tablet answers `f` as a request; the answer must be one frame that decodes whole.
void answer_as_tablet(const Frame& f, TabletApp& app) {
  std::uint8_t out[kMaxFrameSize];
  std::size_t n = 0;
  LinkAction action = LinkAction::none;
  if (answer_request(f, app, {}, out, &n, &action) != Status::ok) return;
  FrameDecoder d;
  Frame answer;
  for (std::size_t i = 0; i < n; ++i) d.push(out[i]);
  if (!d.next(answer) || d.buffered() != 0) std::abort();
}

/// The host reads `f` as an answer: stats and capabilities payloads.
void read_as_host(const Frame& f) {
  LinkStats stats;
  Capabilities caps;
  (void)decode_link_stats(f.bytes(), stats);
  if (f.size > 0) (void)decode_capabilities(f.bytes().subspan(1), caps);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FrameDecoder d;
  Frame f;
  TabletApp app;
  for (std::size_t i = 0; i < size; ++i) {
    d.push(data[i]);
    while (d.next(f)) {
      std::uint8_t out[kMaxFrameSize];
      std::size_t n = 0;
      if (encode_frame(f.kind, f.bytes(), out, &n) != Status::ok) std::abort();
      answer_as_tablet(f, app);
      read_as_host(f);
    }
    if (d.buffered() > 2 * kMaxFrameSize) std::abort();
  }
  bool found = false;
  std::uint8_t probe[kMaxFrameSize];
  std::size_t n = 0;
  const std::uint8_t payload[3] = {0x5A, 0xA5, 0x01};
  (void)encode_frame(0x42, payload, probe, &n);
  // Noise may end in a frame that the copies' bytes complete with a good CRC (the fuzzer builds
  // such collisions from the CRC comparisons it sees): it swallows at most a frame's worth of
  // them, so enough copies to outlast the longest frame, and one more, must show one intact.
  const std::size_t copies = kMaxFrameSize / n + 2;
  for (std::size_t copy = 0; copy < copies; ++copy) {
    for (std::size_t i = 0; i < n; ++i) {
      d.push(probe[i]);
      while (d.next(f)) found = found || (f.kind == 0x42 && f.size == 3 && f.data[1] == 0xA5);
    }
  }
  while (d.next(f) || d.next_when_idle(f)) found = found || (f.kind == 0x42 && f.size == 3 && f.data[1] == 0xA5);
  if (!found) std::abort();
  return 0;
}
