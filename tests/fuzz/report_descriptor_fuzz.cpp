// libFuzzer target: the HID report-descriptor parser, pen discovery and the decoder on arbitrary
// bytes. The first two bytes (little-endian) give the descriptor's length; what follows it is a
// stream of reports, so that the layouts that do parse are also exercised by the decoder and
// normalizer.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/hid/report_descriptor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t split = std::min<std::size_t>(size - 2, data[0] | (data[1] << 8));
  std::span<const std::uint8_t> descriptor(data + 2, split);
  std::span<const std::uint8_t> rest(data + 2 + split, size - 2 - split);

  (void)inkshape::host::parse_report_descriptor(descriptor);

  inkshape::host::DeviceInfo device;
  device.name = "fuzz";
  device.report_descriptor.assign(descriptor.begin(), descriptor.end());
  auto pipeline = inkshape::host::PenPipeline::create(device, {}, {});
  if (!pipeline) return 0;
  std::vector<inkshape::host::StrokeEvent> events;
  double t = 0.0;
  // Reports: a length byte, then that many bytes.
  while (!rest.empty()) {
    const std::size_t n = std::min<std::size_t>(rest[0], rest.size() - 1);
    (void)pipeline->feed(rest.subspan(1, n), t, events);
    rest = rest.subspan(1 + n);
    t += 0.005;
    if (events.size() > 4096) events.clear();
  }
  pipeline->device_lost(events);
  return 0;
}
