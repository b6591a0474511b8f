#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "inkshape/host/pen/device_info.h"

namespace inkshape::host {

/// One raw input report as a source delivers it.
struct RawReport {
  std::size_t device = 0;  // index into PenSource::devices()
  double t = 0;            // seconds since the source started
  std::vector<std::uint8_t> bytes;
  std::size_t origin_line = 0;  // for traces: the line it came from
};

struct ReadResult {
  enum class Kind { report, timeout, device_lost, device_added, end_of_stream };
  Kind status = Kind::timeout;
  RawReport report;        // for Kind::report
  std::size_t device = 0;  // for device_lost / device_added
  std::string message;
};

/// Where raw reports come from: a tablet (HidPenSource), a trace (TracePenSource), a pipe from
/// firmware. One small interface so that everything after it is the same for all of them.
class PenSource {
 public:
  virtual ~PenSource() = default;
  /// The devices this source reads, with their descriptors.
  virtual const std::vector<DeviceInfo>& devices() const = 0;
  /// Waits up to `timeout_ms` (negative: forever) for the next report or device change.
  virtual ReadResult read(int timeout_ms) = 0;
};

}  // namespace inkshape::host
