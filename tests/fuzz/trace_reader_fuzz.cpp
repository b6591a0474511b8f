// libFuzzer target: the trace readers (hid-recorder and usbhid-dump text) and, for traces that
// parse, the writer and the whole decode of every device in them.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "inkshape/host/recordings/recording.h"
#include "inkshape/replay/trace_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)inkshape::host::parse_hid_recording(text);
  (void)inkshape::host::parse_usbhid_dump(text);
  auto recording = inkshape::host::parse_trace(text);
  if (!recording) return 0;
  const std::string written = inkshape::host::write_hid_recording(*recording);
  auto again = inkshape::host::parse_hid_recording(written);
  if (!again) __builtin_trap();  // what we write must read back
  (void)inkshape::replay::decode_trace(*recording, {});
  return 0;
}
