#include "viewer_client.h"

#include <cerrno>
#include <cstring>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

namespace inkshape::viewer {

ViewerClient::~ViewerClient() {
  if (fd_ >= 0) ::close(fd_);
}

bool ViewerClient::wait_readable(int timeout_ms) const {
  int fd;
  {
    std::lock_guard lock(mutex_);
    fd = fd_;
  }
  if (fd < 0) return false;
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0;
}

bool ViewerClient::ensure_connected() {
  std::lock_guard lock(mutex_);
  if (fd_ >= 0) return true;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_try_ < std::chrono::milliseconds(500)) return false;
  last_try_ = now;
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path_.c_str(), sizeof(addr.sun_path) - 1);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    error_ = "cannot connect to " + path_ + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  fd_ = fd;
  reader_ = protocol::FrameReader();
  send_locked(protocol::Hello{protocol::kVersion, "inkshape-view 0.1"});
  return true;
}

void ViewerClient::close_connection(const std::string& why) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  disconnected_ = true;
  error_ = why;
}

std::vector<protocol::Frame> ViewerClient::poll() {
  std::lock_guard lock(mutex_);
  std::vector<protocol::Frame> out;
  if (fd_ < 0) return out;
  std::uint8_t buf[1 << 16];
  while (true) {
    const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0) {
      close_connection("the daemon closed the connection");
      break;
    }
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      if (errno == EINTR) continue;
      close_connection(std::strerror(errno));
      break;
    }
    reader_.feed(std::span(buf, static_cast<std::size_t>(n)));
  }
  while (true) {
    auto f = reader_.next();
    if (!f) {
      close_connection("bad frame from the daemon: " + f.error().message);
      break;
    }
    if (!f->has_value()) break;
    out.push_back(std::move(**f));
  }
  return out;
}

void ViewerClient::send(const protocol::Frame& frame) {
  std::lock_guard lock(mutex_);
  send_locked(frame);
}

void ViewerClient::send_locked(const protocol::Frame& frame) {
  if (fd_ < 0) return;
  const auto bytes = protocol::encode(frame);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      close_connection(std::strerror(errno));
      return;
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace inkshape::viewer
