#pragma once

// A bare viewer for tests: connects to a daemon's Unix socket and reads frames.
#include <chrono>
#include <cstring>
#include <functional>
#include <span>
#include <string>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>
#include <vector>

#include "inkshape/protocol/protocol.h"

#include "unix_socket.h"

namespace inkshape::test {

/// Reads frames from `fd` into `frames` until `pred` holds for one read now (true), or the
/// timeout or the end of the stream (false); `reader` keeps a partial frame for the next call.
inline bool read_into(int fd, protocol::FrameReader& reader, std::vector<protocol::Frame>& frames,
                      const std::function<bool(const protocol::Frame&)>& pred, int timeout_ms) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  timeval tv{0, 50'000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  while (std::chrono::steady_clock::now() < until) {
    std::uint8_t buf[65536];
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n == 0) return false;
    if (n > 0) reader.feed(std::span(buf, static_cast<std::size_t>(n)));
    while (true) {
      auto f = reader.next();
      if (!f || !f->has_value()) break;
      frames.push_back(**f);
      if (pred(frames.back())) return true;
    }
  }
  return false;
}

/// Reads frames until `pred` holds for one or the timeout; returns all frames read.
inline std::vector<protocol::Frame> read_frames_until(int fd, const std::function<bool(const protocol::Frame&)>& pred,
                                                      int timeout_ms = 3000) {
  protocol::FrameReader r;
  std::vector<protocol::Frame> out;
  read_into(fd, r, out, pred, timeout_ms);
  return out;
}

/// A viewer that talks back: it keeps every frame it read, and its reader across reads.
class TestViewer {
 public:
  explicit TestViewer(const std::string& socket) : fd_(connect_unix(socket)) {}
  ~TestViewer() {
    if (fd_ >= 0) ::close(fd_);
  }
  TestViewer(const TestViewer&) = delete;
  TestViewer& operator=(const TestViewer&) = delete;
  bool connected() const { return fd_ >= 0; }
  bool send(const protocol::Frame& f) const {
    const auto b = protocol::encode(f);
    return ::send(fd_, b.data(), b.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(b.size());
  }
  /// Reads until `pred` holds for a frame read now, or the timeout; false on the timeout.
  bool read_until(const std::function<bool(const protocol::Frame&)>& pred, int timeout_ms = 15000) {
    return read_into(fd_, reader_, frames, pred, timeout_ms);
  }
  std::vector<protocol::Frame> frames;  // every frame read, in order

 private:
  int fd_;
  protocol::FrameReader reader_;
};

}  // namespace inkshape::test
