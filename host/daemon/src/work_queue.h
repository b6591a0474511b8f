#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "inkshape/host/pen/pen_gestures.h"

namespace inkshape::host {

/// Work for the daemon's model thread: a pen gesture, a poke (viewers' requests are waiting), or
/// the end of the input.
struct Work {
  enum class Kind { gesture, command, input_ended } kind = Kind::gesture;
  Gesture gesture;
  bool is_drag_move() const { return kind == Kind::gesture && std::holds_alternative<gesture::DragMove>(gesture); }
};

/// The pen thread's work for the model thread, in order.
class WorkQueue {
 public:
  /// Queues work; a drag's position replaces one still waiting, so the model thread gets the
  /// latest position and the pen path never waits for it (seed §3.8's live drag).
  void push(Work w) {
    {
      std::lock_guard lock(m_);
      if (w.is_drag_move() && !q_.empty() && q_.back().is_drag_move())
        q_.back() = std::move(w);
      else
        q_.push_back(std::move(w));
    }
    cv_.notify_one();
  }
  void poke() { push({Work::Kind::command, {}}); }
  /// Blocks until there is work, stop, or `timeout` passed (no polling: an idle daemon sleeps).
  /// Returns false on stop; `w` is left empty on a timeout.
  bool pop(std::optional<Work>& w, const std::atomic<bool>& stop, std::chrono::milliseconds timeout) {
    std::unique_lock lock(m_);
    cv_.wait_for(lock, timeout, [&] { return !q_.empty() || stop; });
    w.reset();
    if (q_.empty()) return !stop;
    w = std::move(q_.front());
    q_.pop_front();
    return true;
  }
  void wake_all() { cv_.notify_all(); }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Work> q_;
};

}  // namespace inkshape::host
