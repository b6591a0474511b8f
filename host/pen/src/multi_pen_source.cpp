#include "inkshape/host/pen/multi_pen_source.h"

#include <chrono>

namespace inkshape::host {

MultiPenSource::MultiPenSource(PenBackend backend, int rescan_ms)
    : backend_(std::move(backend)), rescan_ms_(rescan_ms) {
  rescan();  // the devices present at start are opened before the first read
  scanner_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!stop_) {
      cv_.wait_for(lock, std::chrono::milliseconds(rescan_ms_), [&] { return stop_.load(); });
      if (stop_) break;
      lock.unlock();
      rescan();
      lock.lock();
    }
  });
}

MultiPenSource::~MultiPenSource() {
  stop_ = true;
  cv_.notify_all();
  if (scanner_.joinable()) scanner_.join();
  for (auto& r : readers_)
    if (r->thread.joinable()) r->thread.join();
}

void MultiPenSource::rescan() {
  if (!backend_.enumerate) return;
  for (const PenBackend::Found& f : backend_.enumerate()) {
    {
      std::lock_guard lock(mutex_);
      if (keys_.count(f.key)) continue;  // open already (or reopening itself after a replug)
    }
    auto src = backend_.open(f.path);
    if (!src) continue;  // no permission, or gone again: the next rescan tries again
    std::lock_guard lock(mutex_);
    keys_.insert(f.key);
    opened_.emplace_back(std::move(*src), f.path);
    cv_.notify_all();
  }
}

void MultiPenSource::start_reader(std::size_t index, std::unique_ptr<PenSource> source) {
  auto r = std::make_unique<Reader>();
  r->source = std::move(source);
  PenSource* src = r->source.get();
  r->thread = std::thread([this, index, src] {
    while (!stop_) {
      ReadResult res = src->read(250);
      if (res.status == ReadResult::Kind::timeout) continue;
      const bool ended = res.status == ReadResult::Kind::end_of_stream;
      res.report.device += index;  // a source's own device numbers, shifted to ours
      res.device += index;
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(res));
      cv_.notify_all();
      if (ended) return;
    }
  });
  readers_.push_back(std::move(r));
}

ReadResult MultiPenSource::read(int timeout_ms) {
  std::unique_lock lock(mutex_);
  auto ready = [&] { return !queue_.empty() || !opened_.empty(); };
  if (timeout_ms < 0)
    cv_.wait(lock, ready);
  else
    cv_.wait_for(lock, std::chrono::milliseconds(timeout_ms), ready);
  if (!opened_.empty()) {
    // Announce one new device: it joins devices() here, on the reading thread.
    auto [src, path] = std::move(opened_.front());
    opened_.erase(opened_.begin());
    const std::size_t index = devices_.size();
    for (const DeviceInfo& d : src->devices()) devices_.push_back(d);
    start_reader(index, std::move(src));
    ReadResult r;
    r.status = ReadResult::Kind::device_added;
    r.device = index;
    r.message = path;
    return r;
  }
  if (queue_.empty()) return {};
  ReadResult r = std::move(queue_.front());
  queue_.pop_front();
  return r;
}

}  // namespace inkshape::host
