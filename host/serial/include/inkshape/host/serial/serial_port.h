#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "inkshape/util/expected.h"

namespace inkshape::host {

/// A byte link to a tablet's firmware: a serial device or pty (set to raw 8N1 at `baud`), or a
/// Unix socket such as qemu's `-serial unix:PATH,server=on` chardev (docs/serial_link.md §1).
class SerialPort {
 public:
  /// Opens `path`: a socket is connected, anything else is opened as a terminal, exclusively and
  /// raw, without flow control. A baud rate the port cannot set is an error that names the ones it
  /// can.
  static Expected<SerialPort> open(const std::string& path, std::uint32_t baud = 1'000'000);

  SerialPort(SerialPort&& other) noexcept;
  SerialPort& operator=(SerialPort&& other) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort();

  enum class Status { ok, timeout, closed };
  /// Waits up to `timeout_ms` (negative: forever) and appends what arrived to `out`. `closed`
  /// when the other end hung up (qemu exited, the adapter was unplugged).
  Status read(int timeout_ms, std::string& out);
  /// Writes all of `bytes`; false when the link is gone, or when it has had no room for
  /// `timeout_ms` (a tablet that stopped reading never blocks the host).
  bool write(std::span<const std::uint8_t> bytes, int timeout_ms = 1000);
  const std::string& path() const { return path_; }

 private:
  SerialPort(int fd, std::string path, bool socket) : fd_(fd), path_(std::move(path)), socket_(socket) {}
  int fd_ = -1;
  std::string path_;
  bool socket_ = false;
};

}  // namespace inkshape::host
