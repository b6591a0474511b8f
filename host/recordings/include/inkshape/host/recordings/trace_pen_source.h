#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "inkshape/host/pen/pen_source.h"
#include "inkshape/host/recordings/recording.h"

namespace inkshape::host {

struct PlaybackOptions {
  /// 1 plays in real time, 2 twice as fast; 0 plays as fast as possible.
  double speed = 1.0;
  /// Longer pauses are cut to this (hid-replay's rule), and time going backwards waits not at all.
  double max_gap_s = 2.0;
  /// The devices' identity as the trace should be read (descriptor, VID:PID).
  RecordedDeviceOverrides overrides;
};

/// A PenSource that plays a recording instead of a tablet: real time, scaled, or as fast as
/// possible. Reports arrive with the recording's timestamps (gaps capped); after the last one,
/// read() says end_of_stream.
class TracePenSource final : public PenSource {
 public:
  TracePenSource(Recording recording, const PlaybackOptions& options = {});

  const std::vector<DeviceInfo>& devices() const override { return devices_; }
  ReadResult read(int timeout_ms) override;

 private:
  Recording recording_;
  PlaybackOptions options_;
  std::vector<DeviceInfo> devices_;
  std::vector<double> play_t_;  // playback time of each event, gaps capped, never decreasing
  std::size_t next_ = 0;
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace inkshape::host
