// libFuzzer target: every trace reader (docs/trace_formats.md: hid-recorder, usbhid-dump,
// evemu, evdev-dump, libinput record) and, for traces that parse, the writer and the whole decode
// of every device in them (an evdev recording through its translation to HID reports).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "inkshape/host/recordings/evdev_recording.h"
#include "inkshape/host/recordings/libinput_record.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/replay/trace_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace inkshape::host;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)parse_hid_recording(text);
  (void)parse_usbhid_dump(text);
  for (auto evdev : {parse_evemu(text), parse_evdev_dump(text), parse_libinput_record(text)}) {
    if (!evdev) continue;
    auto written = parse_evemu(write_evemu(*evdev));
    if (!written || written->events.size() != evdev->events.size()) __builtin_trap();  // evemu reads back
  }
  auto recording = parse_trace(text);
  if (!recording) return 0;
  auto again = parse_hid_recording(write_hid_recording(*recording));
  if (!again) __builtin_trap();  // what we write must read back
  (void)inkshape::replay::decode_trace(*recording, {});
  return 0;
}
