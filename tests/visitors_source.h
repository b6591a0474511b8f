#pragma once

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "inkshape/host/pen/pen_source.h"
#include "inkshape/host/recordings/recording.h"

namespace inkshape::test {

/// Kiosk visitors for the daemon: each recording played as fast as the daemon reads it, then
/// `gap` of silence (timeouts: a visitor walking away); after the last, silence for good (a kiosk
/// never ends its input). Report times run on across visitors. With a negative gap, each visitor
/// waits for release(): a test interleaves the pen with a viewer's requests.
class VisitorsSource final : public host::PenSource {
 public:
  using Clock = std::chrono::steady_clock;

  VisitorsSource(std::vector<host::Recording> visitors, std::chrono::milliseconds gap)
      : visitors_(std::move(visitors)), gap_(gap) {
    devices_.push_back(host::recorded_device_info(visitors_.front(), 0));
  }
  const std::vector<host::DeviceInfo>& devices() const override { return devices_; }
  host::ReadResult read(int timeout_ms) override {
    host::ReadResult r;
    if (done()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      return r;
    }
    if (Clock::now() < quiet_until_ || (gap_.count() < 0 && released_ <= v_)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::min(timeout_ms, 20)));
      return r;
    }
    const auto& events = visitors_[v_].events;
    const host::RecordedEvent& e = events[i_++];
    r.status = host::ReadResult::Kind::report;
    r.report.bytes = e.bytes;
    r.report.t = t_base_ + static_cast<double>(e.time_us) / 1e6;
    if (i_ == events.size()) {
      t_base_ += static_cast<double>(events.back().time_us) / 1e6 + 10;
      i_ = 0;
      ++v_;
      quiet_until_ = Clock::now() + gap_;
    }
    return r;
  }
  /// Every visitor has been played.
  bool done() const { return v_ >= visitors_.size(); }
  /// With a negative gap: the next visitor may come.
  void release() { ++released_; }

 private:
  std::vector<host::Recording> visitors_;
  std::vector<host::DeviceInfo> devices_;
  std::chrono::milliseconds gap_;
  std::atomic<std::size_t> v_ = 0, released_ = 0;
  std::size_t i_ = 0;
  double t_base_ = 0;
  Clock::time_point quiet_until_{};
};

}  // namespace inkshape::test
