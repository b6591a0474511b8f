#include "inkshape/host/recordings/trace_pen_source.h"

#include <algorithm>
#include <thread>

namespace inkshape::host {

TracePenSource::TracePenSource(Recording recording, const PlaybackOptions& options)
    : recording_(std::move(recording)), options_(options) {
  for (std::size_t i = 0; i < recording_.devices.size(); ++i)
    devices_.push_back(recorded_device_info(recording_, i, options.overrides));
  double t = 0;
  for (std::size_t i = 0; i < recording_.events.size(); ++i) {
    if (i > 0) {
      const double dt = static_cast<double>(recording_.events[i].time_us - recording_.events[i - 1].time_us) / 1e6;
      t += std::clamp(dt, 0.0, options_.max_gap_s);
    }
    play_t_.push_back(t);
  }
}

ReadResult TracePenSource::read(int timeout_ms) {
  ReadResult r;
  if (next_ >= recording_.events.size()) {
    r.status = ReadResult::Kind::end_of_stream;
    return r;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    start_ = now;
  }
  if (options_.speed > 0) {
    const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(play_t_[next_] / options_.speed));
    if (due > now) {
      if (timeout_ms >= 0 && due - now > std::chrono::milliseconds(timeout_ms)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
        return r;  // timeout
      }
      std::this_thread::sleep_until(due);
    }
  }
  const RecordedEvent& e = recording_.events[next_];
  r.status = ReadResult::Kind::report;
  r.report.device = e.device;
  r.report.t = play_t_[next_];
  r.report.bytes = e.bytes;
  r.report.origin_line = e.line;
  ++next_;
  return r;
}

}  // namespace inkshape::host
