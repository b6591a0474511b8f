#include "tablet_commands.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "inkshape/host/evdev/evdev_nodes.h"
#include "inkshape/host/hidapi/hid_pen_source.h"
#include "inkshape/host/pen/device_access.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/host/tablets/open_tablet.h"
#include "inkshape/util/text_file.h"

#include "fail.h"

namespace inkshape::replay {
namespace {

using nlohmann::json;

/// One node of `devices`: where it is, what it is and whether this user may open it.
struct ListedNode {
  std::string path, name, kind;
  std::uint16_t vendor_id = 0, product_id = 0;
  int interface = -1;
  std::uint16_t usage_page = 0;
};

std::vector<ListedNode> listed_nodes(const std::vector<host::HidDeviceEntry>& hid) {
  std::vector<ListedNode> nodes;
  for (const auto& d : hid)
    nodes.push_back({d.path, d.name, "hidraw", d.vendor_id, d.product_id, d.interface, d.usage_page});
  for (const auto& d : host::enumerate_evdev_pens())
    nodes.push_back({d.path, d.name, "evdev", d.vendor_id, d.product_id, -1, 0});
  return nodes;
}

/// The tablet to record: a serial link's tablet, an evdev node as the digitizer it is presented
/// as, or a hidraw node.
Expected<std::unique_ptr<host::PenSource>> open_recorded(const RecordOptions& o) {
  host::TabletOpenOptions to;
  if (!o.vid_pid.empty()) {
    unsigned v = 0, p = 0;
    if (std::sscanf(o.vid_pid.c_str(), "%x:%x", &v, &p) != 2 || v > 0xFFFF || p > 0xFFFF)
      return make_error("--vid-pid needs VVVV:PPPP in hex");
    to.vendor_id = static_cast<std::uint16_t>(v);
    to.product_id = static_cast<std::uint16_t>(p);
  }
  // The bundled quirks let open() switch UC-Logic tablets to native mode, as the daemon does.
  if (auto quirks = host::load_quirks_dir(host::default_quirks_dir())) to.quirks = std::move(*quirks);
  to.warn = [](const std::string& m) { std::fprintf(stderr, "warning: %s\n", m.c_str()); };
  to.serial = !o.serial.empty();
  to.serial_rate_hz = o.serial_rate_hz;
  return host::open_tablet(to.serial ? o.serial : o.device, to);
}

}  // namespace

int devices_command(bool as_json) {
  auto hid = host::enumerate_pen_devices();
  if (!hid) return fail(hid.error().message);
  const std::vector<ListedNode> nodes = listed_nodes(*hid);
  if (as_json) {
    json arr = json::array();
    for (const auto& d : nodes) {
      char vp[16];
      std::snprintf(vp, sizeof vp, "%04x:%04x", d.vendor_id, d.product_id);
      const host::DeviceAccess access = host::device_access(d.path);
      json entry = {{"path", d.path},
                    {"name", d.name},
                    {"kind", d.kind},
                    {"vid_pid", vp},
                    {"access", access.ok ? "ok" : "denied"}};
      if (d.kind == "hidraw") entry["interface"] = d.interface, entry["usage_page"] = d.usage_page;
      if (!access.ok) entry["fix"] = access.fix;
      arr.push_back(entry);
    }
    std::cout << arr.dump(2) << "\n";
    return 0;
  }
  if (nodes.empty()) {
    std::printf(
        "no pen tablet found (no HID device with a Digitizers-page collection, and no evdev node with a pen)\n");
    return 0;
  }
  for (const auto& d : nodes) {
    const host::DeviceAccess access = host::device_access(d.path);
    if (d.kind == "hidraw")
      std::printf("%s  %04x:%04x  interface %d  usage page 0x%04x  %s  [%s]\n", d.path.c_str(), d.vendor_id,
                  d.product_id, d.interface, d.usage_page, d.name.c_str(), access.ok ? "access ok" : "no access");
    else
      std::printf("%s  %04x:%04x  evdev pen  %s  [%s]\n", d.path.c_str(), d.vendor_id, d.product_id, d.name.c_str(),
                  access.ok ? "access ok" : "no access");
    if (!access.ok) std::printf("  %s\n  fix: %s\n", access.problem.c_str(), access.fix.c_str());
  }
  return 0;
}


int record_command(const RecordOptions& o) {
  const std::string& out = o.output;
  const double seconds = o.seconds;
  auto src = open_recorded(o);
  if (!src) return fail(src.error().message);
  host::Recording rec;
  for (const auto& d : (*src)->devices()) {
    host::RecordedDevice rd;
    rd.name = d.name;
    rd.phys = d.path;
    rd.bus = d.bus;
    rd.vendor_id = d.vendor_id;
    rd.product_id = d.product_id;
    rd.descriptor = d.report_descriptor;
    rec.devices.push_back(rd);
  }
  std::fprintf(stderr, "recording %s; press Ctrl-C to stop\n", (*src)->devices().front().name.c_str());
  const auto start = std::chrono::steady_clock::now();
  while (seconds <= 0 || std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds) {
    const host::ReadResult r = (*src)->read(200);
    if (r.status == host::ReadResult::Kind::report) {
      rec.events.push_back({r.report.device, static_cast<std::int64_t>(r.report.t * 1e6), r.report.bytes, 0});
      // Written as it goes so that an interrupted recording is not lost.
      if (rec.events.size() % 200 == 0) (void)util::write_file_atomic(out, host::write_hid_recording(rec));
    } else if (r.status == host::ReadResult::Kind::device_lost && !o.serial.empty()) {
      std::fprintf(stderr, "%s; the recording ends (%zu reports)\n", r.message.c_str(), rec.events.size());
      break;  // a serial link closes when its emulator exits or its adapter is unplugged
    } else if (r.status == host::ReadResult::Kind::device_lost) {
      std::fprintf(stderr, "device lost: %s; waiting for it to come back\n", r.message.c_str());
    }
  }
  if (auto r = util::write_file_atomic(out, host::write_hid_recording(rec)); !r) return fail(r.error().message);
  return 0;
}

}  // namespace inkshape::replay
