#pragma once

#include <cstdint>
#include <string>

namespace inkshape::replay {

/// `record`'s options: the tablet (a node, a VID:PID or a serial link) and the trace to write.
struct RecordOptions {
  std::string device, vid_pid, serial, output;
  std::uint16_t serial_rate_hz = 0;  // 0: the tablet's own
  double seconds = 0;                // 0: until interrupted
};

/// `devices`: every pen tablet node, hidraw and evdev, with whether this user may open it and, when
/// not, the fix (README, "Using a real tablet"); as text or JSON.
int devices_command(bool as_json);

/// `record`: the tablet's reports into a hid-recorder trace, until interrupted or `seconds`.
int record_command(const RecordOptions& o);

}  // namespace inkshape::replay
