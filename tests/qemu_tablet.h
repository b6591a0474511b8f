#pragma once

// The tablet firmware image booted under qemu-system-arm (mps2-an386) for the tests and the
// benchmarks: its UART is the serial link the host reads.

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <optional>
#include <poll.h>
#include <signal.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace inkshape::test {

/// qemu-system-arm on PATH, or nothing.
inline std::optional<std::string> find_qemu_arm() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t end = dirs.find(':', at);
    const std::string dir = dirs.substr(at, end == std::string::npos ? std::string::npos : end - at);
    const std::string candidate = dir + "/qemu-system-arm";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return std::nullopt;
}

/// Why the emulated tablet cannot run here, or nothing when it can.
inline std::optional<std::string> qemu_tablet_unavailable(const std::string& elf) {
  if (!find_qemu_arm())
    return "qemu-system-arm is not installed (scripts/bootstrap installs it): the firmware is not booted";
  if (!std::filesystem::exists(elf))
    return "no firmware image at " + elf + " (arm-none-eabi-g++ was missing when the build was configured)";
  return std::nullopt;
}

/// One run of the firmware under qemu, its UART on the chardev `serial` (qemu's -serial value).
class QemuTablet {
 public:
  QemuTablet(const std::string& elf, const std::string& serial, const std::vector<std::string>& extra = {}) {
    int out[2];
    if (::pipe2(out, O_CLOEXEC) != 0) return;
    std::vector<std::string> args = {*find_qemu_arm(),
                                     "-machine",
                                     "mps2-an386",
                                     "-display",
                                     "none",
                                     "-monitor",
                                     "none",
                                     "-semihosting-config",
                                     "enable=on,target=native",
                                     "-serial",
                                     serial,
                                     "-kernel",
                                     elf};
    args.insert(args.end(), extra.begin(), extra.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      ::dup2(out[1], 2);
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    out_ = out[0];
  }
  ~QemuTablet() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      (void)wait(0);
    }
    if (out_ >= 0) ::close(out_);
  }
  QemuTablet(const QemuTablet&) = delete;
  QemuTablet& operator=(const QemuTablet&) = delete;

  /// The pty qemu made for `-serial pty`, from what it printed; empty after `timeout_ms`.
  std::string wait_for_pty(int timeout_ms = 10000) {
    const std::string marker = "redirected to ";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < deadline) {
      read_output(50);
      const std::size_t at = output_.find(marker);
      const std::size_t end = at == std::string::npos ? at : output_.find(' ', at + marker.size());
      if (end != std::string::npos) return output_.substr(at + marker.size(), end - at - marker.size());
    }
    return {};
  }

  /// Waits up to `timeout_ms` for qemu to exit; its exit status, or -1 if it is still running.
  int wait(int timeout_ms) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      if (std::chrono::steady_clock::now() >= deadline) return -1;
      read_output(20);
    }
  }
  bool started() const { return pid_ > 0; }
  const std::string& output() const { return output_; }

 private:
  void read_output(int timeout_ms) {
    pollfd p{out_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return;
    char buf[512];
    const ssize_t n = ::read(out_, buf, sizeof buf);
    if (n > 0) output_.append(buf, static_cast<std::size_t>(n));
  }

  pid_t pid_ = -1;
  int out_ = -1;
  bool exited_ = false;
  std::string output_;
};

}  // namespace inkshape::test
