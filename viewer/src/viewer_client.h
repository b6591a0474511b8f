#pragma once

#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "inkshape/protocol/protocol.h"

namespace inkshape::viewer {

/// The viewer's end of the socket: connects (and reconnects when the daemon restarts), reads
/// frames without blocking, sends commands. Thread-safe: one thread may read while another sends.
class ViewerClient {
 public:
  explicit ViewerClient(std::string socket_path) : path_(std::move(socket_path)) {}
  ~ViewerClient();
  ViewerClient(const ViewerClient&) = delete;
  ViewerClient& operator=(const ViewerClient&) = delete;

  /// Tries to connect when not connected (at most every 500 ms). True when connected.
  bool ensure_connected();
  bool connected() const {
    std::lock_guard lock(mutex_);
    return fd_ >= 0;
  }
  /// Frames that arrived; on a broken stream the connection is closed (and retried later).
  std::vector<protocol::Frame> poll();
  void send(const protocol::Frame& frame);
  /// Blocks until the socket has data or the timeout passes (no lock held while waiting).
  bool wait_readable(int timeout_ms) const;
  /// Set when the connection was lost since the last call.
  bool take_disconnected() {
    std::lock_guard lock(mutex_);
    return std::exchange(disconnected_, false);
  }
  std::string last_error() const {
    std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  void close_connection(const std::string& why);
  void send_locked(const protocol::Frame& frame);
  std::string path_;
  mutable std::mutex mutex_;  // the network thread reads, the UI thread sends
  int fd_ = -1;
  protocol::FrameReader reader_;
  std::chrono::steady_clock::time_point last_try_{};
  bool disconnected_ = false;
  std::string error_;
};

}  // namespace inkshape::viewer
