#pragma once

// The device-proto tablet application behind a Unix socket, in a thread of the test: the same
// request handling and reports as the firmware image, on the host, with faults to order.

#include <atomic>
#include <chrono>
#include <poll.h>
#include <span>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "inkshape/device_proto/pen_script.h"
#include "inkshape/device_proto/serial_frame.h"
#include "inkshape/device_proto/serial_requests.h"
#include "inkshape/device_proto/tablet_app.h"

#include "unix_socket.h"

namespace inkshape::test {

struct FakeTabletFaults {
  int ignore_first_requests = 0;        // requests that get no answer (their frames were lost)
  bool garbage_between_frames = false;  // a noise byte and a false start after every report
  bool silent = false;                  // answers nothing at all
  bool hang_up_after_script = true;     // closes the link once the script is over
};

class FakeSerialTablet {
 public:
  FakeSerialTablet(std::string path, std::span<const device_proto::ScriptSegment> script, FakeTabletFaults faults = {})
      : path_(std::move(path)), sensor_(script), faults_(faults) {
    listen_fd_ = listen_unix(path_);
    thread_ = std::thread([this] { run(); });
  }
  ~FakeSerialTablet() {
    stop_ = true;
    thread_.join();
    ::close(listen_fd_);
    ::unlink(path_.c_str());
  }
  std::size_t reports_sent() const { return reports_; }

  // The ReportPort of ports.h: frames each report onto the socket.
  device_proto::Status send_report(std::span<const std::uint8_t> report) {
    send(device_proto::FrameKind::input_report, report);
    if (faults_.garbage_between_frames) {
      const std::uint8_t noise[3] = {0x42, device_proto::kFrameStart, 0x30};
      (void)::send(fd_, noise, sizeof noise, MSG_NOSIGNAL);
    }
    ++reports_;
    return device_proto::Status::ok;
  }

 private:
  void send(device_proto::FrameKind kind, std::span<const std::uint8_t> data) {
    std::uint8_t out[device_proto::kMaxFrameSize];
    std::size_t n = 0;
    (void)device_proto::encode_frame(static_cast<std::uint8_t>(kind), data, out, &n);
    (void)::send(fd_, out, n, MSG_NOSIGNAL);
  }

  void answer(const device_proto::Frame& request) {
    if (faults_.silent || requests_++ < faults_.ignore_first_requests) return;
    std::uint8_t out[device_proto::kMaxFrameSize];
    std::size_t n = 0;
    device_proto::LinkAction action = device_proto::LinkAction::none;
    (void)device_proto::answer_request(request, app_, {}, out, &n, &action);
    (void)::send(fd_, out, n, MSG_NOSIGNAL);
    if (action == device_proto::LinkAction::started) sensor_.restart(app_.sample_period_us());
  }

  void run() {
    pollfd lp{listen_fd_, POLLIN, 0};
    while (!stop_ && ::poll(&lp, 1, 20) <= 0) {}
    if (stop_) return;
    fd_ = ::accept(listen_fd_, nullptr, nullptr);
    device_proto::FrameDecoder decoder;
    device_proto::Frame frame;
    auto next_tick = std::chrono::steady_clock::now();
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 1) > 0) {
        std::uint8_t buf[256];
        const ssize_t got = ::recv(fd_, buf, sizeof buf, 0);
        if (got <= 0) break;
        for (ssize_t i = 0; i < got; ++i) {
          decoder.push(buf[i]);
          while (decoder.next(frame)) answer(frame);
        }
      }
      if (app_.streaming() && std::chrono::steady_clock::now() >= next_tick) {
        next_tick += std::chrono::microseconds(app_.sample_period_us());
        if (!app_.tick(sensor_, *this) && faults_.hang_up_after_script) break;
      }
      if (!app_.streaming()) next_tick = std::chrono::steady_clock::now();
    }
    ::close(fd_);
  }

  std::string path_;
  device_proto::TabletApp app_{{1000, 10, 2, 0x0100}};
  device_proto::ScriptedPen sensor_;
  FakeTabletFaults faults_;
  int listen_fd_ = -1;
  int fd_ = -1;
  int requests_ = 0;
  std::atomic<std::size_t> reports_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace inkshape::test
