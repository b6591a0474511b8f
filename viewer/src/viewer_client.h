#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "inkshape/host/protocol.h"

namespace inkshape::viewer {

/// The viewer's end of the socket: connects (and reconnects when the daemon restarts), reads
/// frames without blocking, sends commands.
class ViewerClient {
 public:
  explicit ViewerClient(std::string socket_path) : path_(std::move(socket_path)) {}
  ~ViewerClient();
  ViewerClient(const ViewerClient&) = delete;
  ViewerClient& operator=(const ViewerClient&) = delete;

  /// Tries to connect when not connected (at most every 500 ms). True when connected.
  bool ensure_connected();
  bool connected() const { return fd_ >= 0; }
  /// Frames that arrived; on a broken stream the connection is closed (and retried later).
  std::vector<host::protocol::Frame> poll();
  void send(const host::protocol::Frame& frame);
  /// Set when the connection was lost since the last call.
  bool take_disconnected() { return std::exchange(disconnected_, false); }
  const std::string& last_error() const { return error_; }

 private:
  void close_connection(const std::string& why);
  std::string path_;
  int fd_ = -1;
  host::protocol::FrameReader reader_;
  std::chrono::steady_clock::time_point last_try_{};
  bool disconnected_ = false;
  std::string error_;
};

}  // namespace inkshape::viewer
