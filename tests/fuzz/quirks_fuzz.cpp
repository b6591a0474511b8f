// libFuzzer target: device quirk files (docs/quirks.md) through the reader, and a reader's quirks
// applied to a device each one matches, which then decodes a few reports: a file either reads or is an error naming its line, never a
// crash; what reads resolves the device or refuses it with a reason.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/pen/quirks.h"

namespace {

/// A pen tablet's descriptor (an opaque digitizer: tip, barrel, X, Y, pressure) for the quirks to
/// apply to.
constexpr std::uint8_t kPenDescriptor[] = {
    0x05, 0x0D, 0x09, 0x02, 0xA1, 0x01, 0x85, 0x07, 0x09, 0x20, 0xA1, 0x00, 0x09, 0x42, 0x09, 0x44, 0x09, 0x32,
    0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x03, 0x81, 0x02, 0x95, 0x05, 0x81, 0x03, 0x05, 0x01, 0x09, 0x30,
    0x09, 0x31, 0x26, 0xFF, 0x7F, 0x75, 0x10, 0x95, 0x02, 0x81, 0x02, 0x05, 0x0D, 0x09, 0x30, 0x26, 0xFF, 0x1F,
    0x95, 0x01, 0x81, 0x02, 0xC0, 0xC0};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace inkshape::host;
  auto quirks = parse_quirks(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.quirks");
  if (!quirks) return 0;
  const std::uint8_t reports[][8] = {{7, 0x01, 0x00, 0x10, 0x00, 0x10, 0x00, 0x08}, {7, 0x00, 0x10, 0x20, 0, 0, 0, 0}};
  for (const Quirk& q : *quirks) {  // a device each quirk matches, so that it applies
    DeviceInfo device;
    device.name = "fuzz tablet " + q.name_contains.value_or("");
    device.vendor_id = q.vendor_id.value_or(0x256c);
    device.product_id = q.product_id.value_or(0x006d);
    device.report_descriptor.assign(std::begin(kPenDescriptor), std::end(kPenDescriptor));
    auto resolved = resolve_device(device, *quirks, {});
    if (!resolved) continue;
    PenPipeline pipeline = PenPipeline::from_resolved(std::move(*resolved));
    std::vector<StrokeEvent> events;
    for (const auto& r : reports) (void)pipeline.feed(r, 0.01, events);
  }
  return 0;
}
