#include "inkshape/host/evdev/evdev_node.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <poll.h>
#include <unistd.h>

#include "inkshape/host/pen/device_access.h"

namespace inkshape::host {

namespace {

std::optional<EvdevAxis> axis_of(libevdev* dev, unsigned code) {
  const input_absinfo* a = libevdev_get_abs_info(dev, code);
  if (!a) return std::nullopt;
  return EvdevAxis{a->minimum, a->maximum, a->resolution, a->value};
}

EvdevDevice describe(libevdev* dev, const std::string& path) {
  EvdevDevice d;
  d.path = path;
  d.name = libevdev_get_name(dev) ? libevdev_get_name(dev) : "";
  d.bus = static_cast<std::uint16_t>(libevdev_get_id_bustype(dev));
  d.vendor_id = static_cast<std::uint16_t>(libevdev_get_id_vendor(dev));
  d.product_id = static_cast<std::uint16_t>(libevdev_get_id_product(dev));
  d.x = axis_of(dev, ABS_X);
  d.y = axis_of(dev, ABS_Y);
  d.pressure = axis_of(dev, ABS_PRESSURE);
  d.tilt_x = axis_of(dev, ABS_TILT_X);
  d.tilt_y = axis_of(dev, ABS_TILT_Y);
  for (unsigned k = 0; k <= KEY_MAX; ++k)
    if (libevdev_has_event_code(dev, EV_KEY, k)) d.keys.insert(static_cast<std::uint16_t>(k));
  d.direct = libevdev_has_property(dev, INPUT_PROP_DIRECT) == 1;
  return d;
}

class LibevdevNode final : public EvdevNode {
 public:
  LibevdevNode(int fd, libevdev* dev, EvdevDevice device) : fd_(fd), dev_(dev), device_(std::move(device)) {}
  ~LibevdevNode() override {
    libevdev_free(dev_);
    ::close(fd_);
  }
  LibevdevNode(const LibevdevNode&) = delete;
  LibevdevNode& operator=(const LibevdevNode&) = delete;

  const EvdevDevice& device() const override { return device_; }

  Status read(int timeout_ms, std::vector<EvdevEvent>& out) override {
    pollfd p{fd_, POLLIN, 0};
    const int n = ::poll(&p, 1, timeout_ms);
    if (n < 0) return errno == EINTR ? Status::timeout : Status::gone;
    if (n == 0) return Status::timeout;
    if (p.revents & (POLLERR | POLLHUP | POLLNVAL)) return Status::gone;
    const std::size_t before = out.size();
    for (;;) {
      input_event ev{};
      const int rc = libevdev_next_event(dev_, syncing_ ? LIBEVDEV_READ_FLAG_SYNC : LIBEVDEV_READ_FLAG_NORMAL, &ev);
      if (rc == LIBEVDEV_READ_STATUS_SYNC && !syncing_) {
        syncing_ = true;  // ev is the SYN_DROPPED: what follows is the resync, not to be dropped
        continue;
      }
      if (rc == -EAGAIN) {
        if (!syncing_) break;
        syncing_ = false;  // the resync is complete; read on in normal mode
        continue;
      }
      if (rc < 0) return Status::gone;  // -ENODEV: unplugged
      out.push_back({static_cast<std::int64_t>(ev.input_event_sec) * 1'000'000 + ev.input_event_usec, ev.type, ev.code,
                     ev.value, 0});
    }
    return out.size() > before ? Status::events : Status::timeout;
  }

 private:
  int fd_;
  libevdev* dev_;
  EvdevDevice device_;
  bool syncing_ = false;
};

}  // namespace

Expected<std::unique_ptr<EvdevNode>> open_evdev_node(const std::string& path, bool grab) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (const DeviceAccess access = device_access(path); !access.ok)
      return make_error(access.problem + "\n  fix: " + access.fix);
    return make_error("cannot open " + path + ": " + std::strerror(err));
  }
  libevdev* dev = nullptr;
  if (const int rc = libevdev_new_from_fd(fd, &dev); rc < 0) {
    ::close(fd);
    return make_error(path + " is not an evdev node (" + std::strerror(-rc) +
                      "): give a /dev/input/eventN of the tablet");
  }
  auto fail = [&](const std::string& why) {
    libevdev_free(dev);
    ::close(fd);
    return make_error(why);
  };
  // Event times on the clock the source measures from (steady_clock is CLOCK_MONOTONIC).
  if (const int rc = libevdev_set_clock_id(dev, CLOCK_MONOTONIC); rc != 0)
    return fail(path + ": cannot time its events on the monotonic clock (" + std::strerror(rc < 0 ? -rc : errno) + ")");
  EvdevDevice d = describe(dev, path);
  if (!d.is_pen_tablet())
    return fail(path + " (" + d.name + ") is not a pen tablet: it has no absolute X and Y with a pen tool");
  if (grab) {
    if (const int rc = libevdev_grab(dev, LIBEVDEV_GRAB); rc < 0)
      return fail("cannot grab " + path + " (" + std::strerror(-rc) +
                  "): another program holds it (or run with --no-grab, kiosk key grab = no)");
  }
  return std::unique_ptr<EvdevNode>(std::make_unique<LibevdevNode>(fd, dev, std::move(d)));
}

}  // namespace inkshape::host
