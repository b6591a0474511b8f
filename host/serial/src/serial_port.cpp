#include "inkshape/host/serial/serial_port.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <optional>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <termios.h>
#include <unistd.h>

namespace inkshape::host {
namespace {

constexpr const char* kSupportedBauds = "115200, 230400, 460800, 921600, 1000000 or 2000000";

std::optional<speed_t> termios_speed(std::uint32_t baud) {
  switch (baud) {
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    default: return std::nullopt;
  }
}

Expected<int> connect_socket(const std::string& path) {
  sockaddr_un addr{};
  if (path.size() >= sizeof(addr.sun_path)) return make_error(path + ": socket path too long");
  addr.sun_family = AF_UNIX;
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return make_error(path + ": " + std::strerror(errno));
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    const int e = errno;
    ::close(fd);
    return make_error(path + ": cannot connect: " + std::strerror(e) + " (is the emulator running?)");
  }
  return fd;
}

// Raw 8N1 at `speed`, with no flow control of either kind (a tablet's firmware sends no XON/XOFF
// and drives no RTS/CTS; a port left with CRTSCTS on by another program would never send).
bool set_raw(int fd, speed_t speed) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) return false;
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  ::cfsetispeed(&t, speed);
  ::cfsetospeed(&t, speed);
  return ::tcsetattr(fd, TCSANOW, &t) == 0;
}

// The terminal, exclusively (TIOCEXCL: no other program opens it while we read, root aside) and
// non-blocking (reads and writes wait in poll, with a timeout).
Expected<int> open_terminal(const std::string& path, std::uint32_t baud) {
  const std::optional<speed_t> speed = termios_speed(baud);
  if (!speed) return make_error(path + ": " + std::to_string(baud) + " baud is not supported (" + kSupportedBauds + ")");
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) {
    const int e = errno;
    std::string hint = e == EACCES  ? " (add yourself to the dialout group: sudo usermod -aG dialout $USER)"
                       : e == EBUSY ? " (another program has it open exclusively)"
                                    : "";
    return make_error(path + ": " + std::strerror(e) + hint);
  }
  termios probe{};
  if (::tcgetattr(fd, &probe) != 0) {
    ::close(fd);
    return make_error(path + ": not a serial device or socket");
  }
  if (::ioctl(fd, TIOCEXCL) != 0 || !set_raw(fd, *speed)) {
    const int e = errno;
    ::close(fd);
    return make_error(path + ": cannot set raw mode: " + std::strerror(e));
  }
  return fd;
}

}  // namespace

Expected<SerialPort> SerialPort::open(const std::string& path, std::uint32_t baud) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return make_error(path + ": " + std::strerror(errno));
  const bool socket = S_ISSOCK(st.st_mode);
  auto fd = socket ? connect_socket(path) : open_terminal(path, baud);
  if (!fd) return fd.error();
  return SerialPort(*fd, path, socket);
}

SerialPort::SerialPort(SerialPort&& other) noexcept
    : fd_(other.fd_), path_(std::move(other.path_)), socket_(other.socket_) {
  other.fd_ = -1;
}

SerialPort& SerialPort::operator=(SerialPort&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    path_ = std::move(other.path_);
    socket_ = other.socket_;
    other.fd_ = -1;
  }
  return *this;
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

SerialPort::Status SerialPort::read(int timeout_ms, std::string& out) {
  if (fd_ < 0) return Status::closed;
  pollfd p{fd_, POLLIN, 0};
  const int n = ::poll(&p, 1, timeout_ms);
  if (n < 0) return errno == EINTR ? Status::timeout : Status::closed;
  if (n == 0) return Status::timeout;
  char buf[4096];
  const ssize_t got = ::read(fd_, buf, sizeof(buf));
  if (got > 0) {
    out.append(buf, static_cast<std::size_t>(got));
    return Status::ok;
  }
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) return Status::timeout;
  return Status::closed;  // 0: the socket's peer closed; EIO: the pty's master is gone
}

bool SerialPort::write(std::span<const std::uint8_t> bytes, int timeout_ms) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = socket_ ? ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL)
                              : ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd_, POLLOUT, 0};  // the link is full: wait for room, but not for ever
      if (::poll(&p, 1, timeout_ms) <= 0 || (p.revents & (POLLERR | POLLHUP))) return false;
      continue;
    }
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace inkshape::host
