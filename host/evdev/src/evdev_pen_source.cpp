#include "inkshape/host/evdev/evdev_pen_source.h"

#include <algorithm>
#include <thread>

#include "inkshape/host/evdev/evdev_reports.h"

namespace inkshape::host {

Expected<std::unique_ptr<EvdevPenSource>> EvdevPenSource::open(const EvdevOpenOptions& options) {
  auto node = options.opener(options.path, options.grab);
  if (!node) return node.error();
  return std::unique_ptr<EvdevPenSource>(new EvdevPenSource(std::move(*node), options));
}

EvdevPenSource::EvdevPenSource(std::unique_ptr<EvdevNode> node, EvdevOpenOptions options)
    : options_(std::move(options)), start_(std::chrono::steady_clock::now()) {
  adopt(std::move(node));
}

void EvdevPenSource::adopt(std::unique_ptr<EvdevNode> node) {
  node_ = std::move(node);
  device_ = node_->device();
  state_.emplace(device_);
  if (devices_.empty())
    devices_.push_back(evdev_device_info(device_));
  else
    devices_[0].path = device_.path;  // the same tablet, perhaps at another event number
}

bool EvdevPenSource::try_reopen() {
  for (const EvdevDevice& d : enumerate_evdev_pens(options_.scan)) {
    if (d.name != device_.name || d.vendor_id != device_.vendor_id || d.product_id != device_.product_id) continue;
    auto node = options_.opener(d.path, options_.grab);
    if (!node) continue;
    adopt(std::move(*node));
    return true;
  }
  return false;
}

ReadResult EvdevPenSource::wait_for_replug(int timeout_ms) {
  ReadResult r;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_poll_ >= std::chrono::milliseconds(options_.reopen_poll_ms)) {
    last_poll_ = now;
    if (try_reopen()) {
      r.status = ReadResult::Kind::device_added;
      r.message = device_.path;
      return r;
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(
      timeout_ms < 0 ? options_.reopen_poll_ms : std::min(timeout_ms, options_.reopen_poll_ms)));
  return r;
}

ReadResult EvdevPenSource::read(int timeout_ms) {
  ReadResult r;
  if (pending_.empty() && node_) {
    events_.clear();
    const EvdevNode::Status status = node_->read(timeout_ms, events_);
    if (status == EvdevNode::Status::gone) {
      r.status = ReadResult::Kind::device_lost;
      r.message = device_.path + ": the tablet was unplugged";
      node_.reset();
      last_poll_ = std::chrono::steady_clock::now();
      return r;
    }
    const double start_s = std::chrono::duration<double>(start_.time_since_epoch()).count();
    for (const EvdevEvent& e : events_) {
      frames_.clear();
      state_->feed(e, frames_);
      for (const EvdevPenFrame& f : frames_)
        pending_.push_back(
            {0, std::max(0.0, static_cast<double>(f.time_us) * 1e-6 - start_s), evdev_report(device_, f), 0});
    }
  }
  if (!node_ && pending_.empty()) return wait_for_replug(timeout_ms);
  if (pending_.empty()) return r;
  r.status = ReadResult::Kind::report;
  r.report = std::move(pending_.front());
  pending_.pop_front();
  return r;
}

}  // namespace inkshape::host
