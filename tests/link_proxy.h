#pragma once

// A relay between qemu's serial chardev (a Unix socket qemu listens on) and the host (a Unix
// socket the relay listens on) that damages the tablet's frames on the way: bits flipped, bytes
// dropped, false start bytes inserted, frames cut short. It parses the clean stream it is given,
// so it knows every frame it forwarded and whether that frame arrived intact.

#include <atomic>
#include <chrono>
#include <poll.h>
#include <random>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "inkshape/device_proto/serial_frame.h"

#include "unix_socket.h"

namespace inkshape::test {

struct LinkDamage {
  std::uint32_t seed = 1;
  std::size_t window = 400;          // frames: damage in every third window of this many frames
  unsigned one_in = 6;               // within a damage window, this share of frames is damaged
  bool drop_first_host_byte = true;  // the host's first request is lost: it must ask again
};

struct ForwardedReport {
  std::vector<std::uint8_t> bytes;  // the input report as the tablet sent it
  bool intact = true;
};

class LinkProxy {
 public:
  LinkProxy(std::string device_socket, std::string host_socket, LinkDamage damage)
      : device_path_(std::move(device_socket)), host_path_(std::move(host_socket)), damage_(damage), rng_(damage.seed) {
    listen_ = listen_unix(host_path_);
    thread_ = std::thread([this] { run(); });
  }
  ~LinkProxy() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    ::close(listen_);
    ::unlink(host_path_.c_str());
  }
  /// Waits for the relay to end (the tablet closed its side) and gives every report it carried.
  const std::vector<ForwardedReport>& finish() {
    if (thread_.joinable()) thread_.join();
    return reports_;
  }

 private:
  int connect_device() {  // qemu creates its socket some time after it starts
    for (int i = 0; i < 200 && !stop_; ++i) {
      if (const int fd = connect_unix(device_path_); fd >= 0) return fd;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return -1;
  }

  /// Damages `f`; false when the frame's own bytes came through unchanged (noise put before it).
  bool damage(std::vector<std::uint8_t>& f) {
    const std::size_t at = rng_() % f.size();
    switch (rng_() % 4) {
      case 0: f[at] ^= static_cast<std::uint8_t>(1u << (rng_() % 8)); return true;
      case 1: f.erase(f.begin() + static_cast<std::ptrdiff_t>(at)); return true;
      case 2: f.insert(f.begin() + static_cast<std::ptrdiff_t>(at), {device_proto::kFrameStart, 40}); return at > 0;
      default: f.resize(f.size() / 2); return true;
    }
  }

  void forward_frame(int host, const device_proto::Frame& fr) {
    std::uint8_t out[device_proto::kMaxFrameSize];
    std::size_t n = 0;
    (void)device_proto::encode_frame(fr.kind, fr.bytes(), out, &n);
    std::vector<std::uint8_t> bytes(out, out + n);
    const bool window = (frames_ / damage_.window) % 3 == 1;
    const bool hit = window && rng_() % damage_.one_in == 0 && damage(bytes);
    ++frames_;
    if (fr.kind == static_cast<std::uint8_t>(device_proto::FrameKind::input_report))
      reports_.push_back({{fr.data, fr.data + fr.size}, !hit});
    (void)::send(host, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  }

  void run() {
    const int device = connect_device();
    pollfd lp{listen_, POLLIN, 0};
    while (!stop_ && ::poll(&lp, 1, 20) <= 0) {}
    const int host = stop_ ? -1 : ::accept(listen_, nullptr, nullptr);
    device_proto::FrameDecoder clean;
    device_proto::Frame fr;
    bool first = damage_.drop_first_host_byte;
    while (!stop_ && device >= 0 && host >= 0) {
      pollfd p[2] = {{device, POLLIN, 0}, {host, POLLIN, 0}};
      if (::poll(p, 2, 50) <= 0) continue;
      std::uint8_t buf[4096];
      if (p[1].revents) {
        ssize_t n = ::recv(host, buf, sizeof buf, 0);
        if (n <= 0) break;
        const std::size_t skip = first ? 1 : 0;
        first = false;
        (void)::send(device, buf + skip, static_cast<std::size_t>(n) - skip, MSG_NOSIGNAL);
      }
      if (p[0].revents) {
        const ssize_t n = ::recv(device, buf, sizeof buf, 0);
        if (n <= 0) break;
        for (ssize_t i = 0; i < n; ++i) {
          clean.push(buf[i]);
          while (clean.next(fr)) forward_frame(host, fr);
        }
      }
    }
    if (host >= 0) ::close(host);
    if (device >= 0) ::close(device);
  }

  std::string device_path_, host_path_;
  LinkDamage damage_;
  std::mt19937 rng_;
  int listen_ = -1;
  std::size_t frames_ = 0;
  std::vector<ForwardedReport> reports_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace inkshape::test
