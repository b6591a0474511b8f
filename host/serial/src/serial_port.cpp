#include "inkshape/host/serial/serial_port.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <termios.h>
#include <unistd.h>

namespace inkshape::host {
namespace {

speed_t termios_speed(std::uint32_t baud) {
  switch (baud) {
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    case 2000000: return B2000000;
    default: return B1000000;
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

Expected<int> open_terminal(const std::string& path, std::uint32_t baud) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    std::string hint = e == EACCES ? " (add yourself to the dialout group: sudo usermod -aG dialout $USER)" : "";
    return make_error(path + ": " + std::strerror(e) + hint);
  }
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    ::close(fd);
    return make_error(path + ": not a serial device or socket");
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  ::cfsetispeed(&t, termios_speed(baud));
  ::cfsetospeed(&t, termios_speed(baud));
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    ::close(fd);
    return make_error(path + ": cannot set raw mode: " + std::strerror(errno));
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

bool SerialPort::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = socket_ ? ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL)
                              : ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace inkshape::host
