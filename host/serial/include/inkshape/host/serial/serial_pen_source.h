#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "inkshape/device_proto/serial_frame.h"
#include "inkshape/device_proto/serial_requests.h"
#include "inkshape/host/pen/pen_source.h"
#include "inkshape/host/serial/serial_port.h"
#include "inkshape/host/serial/tty_identity.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

struct SerialOpenOptions {
  std::string path;  // a serial device, a pty, or a Unix socket (qemu's chardev)
  std::uint32_t baud = 1'000'000;
  std::optional<std::uint16_t> report_rate_hz;  // set through the capabilities feature report
  int request_timeout_ms = 250;  // per attempt; a request whose frame or answer was damaged is sent again
  int request_attempts = 12;     // qemu's pty notices its reader only within a second
  int reopen_poll_ms = 500;      // how often to try the link again after it closed
  TtyRoots tty_roots{};          // where a replugged USB tablet is looked for (tty_identity.h)
};

/// What the host's side of the link has seen.
struct SerialLinkCounters {
  device_proto::FrameErrors frames;  // resynchronizations: garbage, bad lengths, CRC errors
  std::uint32_t retries = 0;         // requests sent again after no answer
};

/// A tablet whose firmware speaks the framed serial protocol of docs/serial_link.md: the
/// device-proto firmware on a board, or under qemu. open() asks the tablet for its identity and
/// its report descriptor (in chunks), sets the report rate if asked, and starts the stream;
/// read() then gives the input reports, which go through the same decoder, normalizer and stroke
/// builder as a USB tablet's. Damaged frames are skipped and counted; the link resynchronizes on
/// the next intact frame. When the link closes, read() says so once and then tries to open it
/// again every reopen_poll_ms: a USB tablet where its by-id link or its serial number now is
/// (it may come back as another ttyACM), anything else at its old path.
class SerialPenSource final : public PenSource {
 public:
  static Expected<std::unique_ptr<SerialPenSource>> open(const SerialOpenOptions& options);

  const std::vector<DeviceInfo>& devices() const override { return devices_; }
  ReadResult read(int timeout_ms) override;

  /// The tablet's own counters (reports sent, its work per report); reports that arrive while
  /// waiting for the answer are kept for read().
  Expected<device_proto::LinkStats> tablet_stats();
  SerialLinkCounters counters() const { return {decoder_.errors(), retries_}; }

 private:
  SerialPenSource(SerialPort port, SerialOpenOptions options);
  Expected<void> handshake();
  Expected<std::vector<std::uint8_t>> read_descriptor();
  Expected<void> set_report_rate(std::uint16_t hz);
  Expected<device_proto::Frame> request(device_proto::FrameKind kind, std::span<const std::uint8_t> data = {});
  bool take_answer(device_proto::FrameKind kind, device_proto::Frame& answer);
  void take_bytes(const std::string& bytes);
  void take_frame(const device_proto::Frame& f, double t);
  void poll_port(int timeout_ms);
  ReadResult try_reopen(int timeout_ms);
  std::optional<std::string> reopen_path() const;
  std::optional<std::string> reconnect();
  double now_s() const;

  std::optional<SerialPort> port_;
  std::optional<TtyIdentity> identity_;  // a USB tty's, found again after a replug
  SerialOpenOptions options_;
  device_proto::FrameDecoder decoder_;
  std::deque<RawReport> pending_;
  std::deque<device_proto::Frame> answers_;
  std::vector<DeviceInfo> devices_;
  std::uint32_t retries_ = 0;
  bool link_closed_ = false;
  std::chrono::steady_clock::time_point last_byte_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_poll_;
};

}  // namespace inkshape::host
