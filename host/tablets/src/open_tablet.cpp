#include "inkshape/host/tablets/open_tablet.h"

#include "inkshape/host/evdev/evdev_nodes.h"
#include "inkshape/host/evdev/evdev_pen_source.h"
#include "inkshape/host/hidapi/hid_pen_source.h"
#include "inkshape/host/pen/multi_pen_source.h"
#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/pen/tablet_nodes.h"
#include "inkshape/host/serial/serial_pen_source.h"

namespace inkshape::host {

namespace {

template <typename Source>
Expected<std::unique_ptr<PenSource>> as_pen_source(Expected<std::unique_ptr<Source>> src) {
  if (!src) return src.error();
  return std::unique_ptr<PenSource>(std::move(*src));
}

Expected<std::unique_ptr<PenSource>> open_hidraw(const std::string& path, const TabletOpenOptions& o) {
  HidOpenOptions ho;
  if (!path.empty()) ho.path = path;
  if (o.vendor_id || o.product_id) {
    ho.vendor_id = o.vendor_id;
    ho.product_id = o.product_id;
  }
  ho.quirks = o.quirks;
  auto src = HidPenSource::open(ho);
  if (!src) return src.error();
  if (!(*src)->init_warning().empty() && o.warn) o.warn((*src)->init_warning());
  return std::unique_ptr<PenSource>(std::move(*src));
}

// The hidraw pen nodes, each marked with whether its reports decode (its descriptor or a quirk).
std::vector<TabletNode> hidraw_nodes(const std::vector<Quirk>& quirks) {
  std::vector<TabletNode> nodes;
  auto pens = enumerate_pen_devices();
  if (!pens) return nodes;
  for (const auto& e : *pens) {
    TabletNode n{e.path, e.name, e.vendor_id, e.product_id, e.interface, true};
    if (auto bytes = read_sysfs_report_descriptor(e.path)) {
      DeviceInfo info;
      info.vendor_id = e.vendor_id;
      info.product_id = e.product_id;
      info.interface = e.interface;
      info.report_descriptor = std::move(*bytes);
      n.decodable = resolve_device(info, quirks, {}).has_value();
    }
    nodes.push_back(std::move(n));
  }
  return nodes;
}

std::vector<TabletNode> evdev_nodes() {
  std::vector<TabletNode> nodes;
  for (const EvdevDevice& d : enumerate_evdev_pens()) nodes.push_back({d.path, d.name, d.vendor_id, d.product_id, -1, true});
  return nodes;
}

}  // namespace

Expected<std::unique_ptr<PenSource>> open_tablet(const std::string& path, const TabletOpenOptions& o) {
  if (o.serial) {
    SerialOpenOptions so;
    so.path = path;
    if (o.serial_rate_hz) so.report_rate_hz = o.serial_rate_hz;
    return as_pen_source(SerialPenSource::open(so));
  }
  if (is_evdev_path(path)) {
    EvdevOpenOptions eo;
    eo.path = path;
    eo.grab = o.grab;
    return as_pen_source(EvdevPenSource::open(eo));
  }
  return open_hidraw(path, o);
}

std::unique_ptr<PenSource> open_every_tablet(const TabletOpenOptions& o, bool evdev_only) {
  PenBackend backend;
  backend.enumerate = [q = o.quirks, evdev_only] {
    return choose_tablet_nodes(evdev_only ? std::vector<TabletNode>{} : hidraw_nodes(q), evdev_nodes());
  };
  backend.open = [o](const std::string& path) { return open_tablet(path, o); };
  return std::make_unique<MultiPenSource>(backend);
}

}  // namespace inkshape::host
