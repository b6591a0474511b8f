#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "inkshape/host/evdev/evdev_node.h"
#include "inkshape/host/evdev/evdev_nodes.h"
#include "inkshape/host/evdev/evdev_pen_state.h"
#include "inkshape/host/pen/pen_source.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

struct EvdevOpenOptions {
  std::string path;          // /dev/input/eventN
  int reopen_poll_ms = 500;  // how often to look for the tablet after it is lost
  EvdevScanOptions scan;     // where it is looked for
  bool grab = true;          // the node's events are inkshape's alone (no desktop cursor) while it reads
  EvdevOpener opener = [](const std::string& node, bool grabbed) { return open_evdev_node(node, grabbed); };
};

/// A pen tablet read through its evdev node, for tablets only the kernel decodes (a vendor
/// protocol, as most Wacoms speak) and those whose hidraw reports have no decodable pen. It
/// presents the pen as the HID digitizer of evdev_reports.h: devices() has its synthesized
/// descriptor and read() gives one report per frame, so the rest of the host is the same for
/// both kinds of node. When the tablet is unplugged, read() says so once and then rescans sysfs
/// until a node with the same name and VID:PID is back (its event number may differ), reopening
/// it, as HidPenSource does for hidraw.
class EvdevPenSource final : public PenSource {
 public:
  static Expected<std::unique_ptr<EvdevPenSource>> open(const EvdevOpenOptions& options);

  const std::vector<DeviceInfo>& devices() const override { return devices_; }
  ReadResult read(int timeout_ms) override;

 private:
  EvdevPenSource(std::unique_ptr<EvdevNode> node, EvdevOpenOptions options);
  void adopt(std::unique_ptr<EvdevNode> node);
  bool try_reopen();
  ReadResult wait_for_replug(int timeout_ms);

  std::unique_ptr<EvdevNode> node_;
  EvdevDevice device_;
  std::optional<EvdevPenState> state_;
  std::vector<DeviceInfo> devices_;
  EvdevOpenOptions options_;
  std::deque<RawReport> pending_;
  std::vector<EvdevEvent> events_;
  std::vector<EvdevPenFrame> frames_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_poll_;
};

}  // namespace inkshape::host
