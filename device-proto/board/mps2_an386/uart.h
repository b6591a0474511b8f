#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/serial_frame.h"
#include "inkshape/device_proto/status.h"

namespace inkshape::board {

/// A single-producer, single-consumer byte ring: one side in an interrupt, the other outside.
template <std::size_t N>
class ByteRing {
  static_assert((N & (N - 1)) == 0, "a power of two");

 public:
  std::size_t free() const { return N - (head_ - tail_); }
  bool empty() const { return head_ == tail_; }
  void put(std::uint8_t b) {
    data_[head_ % N] = b;
    head_ = head_ + 1;
  }
  /// Puts all of `bytes` (the caller checked free()), publishing them at once.
  void put(std::span<const std::uint8_t> bytes) {
    std::uint32_t h = head_;
    for (const std::uint8_t b : bytes) data_[h++ % N] = b;
    head_ = h;
  }
  std::uint8_t take() {
    const std::uint8_t b = data_[tail_ % N];
    tail_ = tail_ + 1;
    return b;
  }

 private:
  std::uint8_t data_[N] = {};
  volatile std::uint32_t head_ = 0;
  volatile std::uint32_t tail_ = 0;
};

/// CMSDK UART0, interrupt-driven both ways: received bytes wait in a ring for the main loop, sent
/// bytes wait in a ring for the transmitter. On the board the UART stands in for the USB
/// interrupt endpoint (docs/serial_link.md).
class Uart {
 public:
  /// Enables the UART at `baud` with its receive and transmit interrupts.
  void init(std::uint32_t baud);
  /// Queues `bytes` whole, or nothing when the ring lacks room (false). Safe from any context.
  bool write(std::span<const std::uint8_t> bytes);
  /// Takes one received byte.
  bool read(std::uint8_t& b);
  bool rx_empty() const { return rx_.empty(); }
  /// Nothing is waiting to be sent.
  bool tx_idle() const { return tx_.empty() && !tx_busy_; }

  void on_rx_interrupt();
  void on_tx_interrupt();

 private:
  void send_next();

  ByteRing<128> rx_;
  ByteRing<512> tx_;
  volatile bool tx_busy_ = false;
};

/// The ReportPort of ports.h over the UART: each input report goes out as one `input_report`
/// frame. A report that does not fit the transmit ring is refused whole, never cut.
struct UartReportPort {
  Uart& uart;
  std::uint32_t& sent;

  device_proto::Status send_report(std::span<const std::uint8_t> report) {
    std::uint8_t frame[device_proto::kMaxFrameSize];
    std::size_t n = 0;
    const auto kind = static_cast<std::uint8_t>(device_proto::FrameKind::input_report);
    const device_proto::Status s = device_proto::encode_frame(kind, report, frame, &n);
    if (s != device_proto::Status::ok) return s;
    if (!uart.write({frame, n})) return device_proto::Status::buffer_too_small;
    ++sent;
    return device_proto::Status::ok;
  }
};

}  // namespace inkshape::board
