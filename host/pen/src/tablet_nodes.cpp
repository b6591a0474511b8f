#include "inkshape/host/pen/tablet_nodes.h"

#include <cstdio>
#include <set>

namespace inkshape::host {

namespace {

std::string vid_pid(const TabletNode& n) {
  char s[16];
  std::snprintf(s, sizeof s, "%04x:%04x", n.vendor_id, n.product_id);
  return s;
}

}  // namespace

std::vector<PenBackend::Found> choose_tablet_nodes(const std::vector<TabletNode>& hidraw,
                                                   const std::vector<TabletNode>& evdev) {
  std::set<std::string> decoded, with_evdev;
  for (const TabletNode& h : hidraw)
    if (h.decodable) decoded.insert(vid_pid(h));
  for (const TabletNode& e : evdev) with_evdev.insert(vid_pid(e));
  std::vector<PenBackend::Found> found;
  for (const TabletNode& h : hidraw)
    if (h.decodable || !with_evdev.count(vid_pid(h)))
      found.push_back({"hidraw:" + vid_pid(h) + ":" + std::to_string(h.interface), h.path});
  for (const TabletNode& e : evdev)
    if (!decoded.count(vid_pid(e))) found.push_back({"evdev:" + vid_pid(e) + ":" + e.name, e.path});
  return found;
}

bool is_evdev_path(const std::string& path) { return path.find("/input/event") != std::string::npos; }

}  // namespace inkshape::host
