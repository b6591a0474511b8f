#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "inkshape/host/pen/pen_source.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// How MultiPenSource finds and opens devices (HidPenSource's functions for tablets; fakes in
/// tests). A key names a physical device across replugs (VID:PID:interface).
struct PenBackend {
  struct Found {
    std::string key;
    std::string path;
  };
  std::function<std::vector<Found>()> enumerate;
  std::function<Expected<std::unique_ptr<PenSource>>(const std::string& path)> open;
};

/// Every connected tablet at once, with hot-plug: a thread per device blocks in its read, and a
/// rescan (every `rescan_ms`) opens devices that appear. New devices are announced by a
/// device_added result whose `device` is their index in devices(); devices() grows only inside
/// read(), so the thread that reads may use it freely. A device that goes away says
/// device_lost (its own source reopens it when it comes back, as HidPenSource does).
class MultiPenSource final : public PenSource {
 public:
  MultiPenSource(PenBackend backend, int rescan_ms = 1000);
  ~MultiPenSource() override;

  const std::vector<DeviceInfo>& devices() const override { return devices_; }
  ReadResult read(int timeout_ms) override;

 private:
  struct Reader {
    std::unique_ptr<PenSource> source;
    std::thread thread;
  };
  void rescan();
  void start_reader(std::size_t index, std::unique_ptr<PenSource> source);

  PenBackend backend_;
  int rescan_ms_;
  std::vector<DeviceInfo> devices_;  // touched by the reading thread only
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<ReadResult> queue_;
  std::vector<std::pair<std::unique_ptr<PenSource>, std::string>> opened_;  // by the rescan, not yet announced
  std::set<std::string> keys_;
  std::vector<std::unique_ptr<Reader>> readers_;
  std::atomic<bool> stop_{false};
  std::thread scanner_;
};

}  // namespace inkshape::host
