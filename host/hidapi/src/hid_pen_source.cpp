#include "inkshape/host/hidapi/hid_pen_source.h"

#include <cstdio>
#include <cwchar>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include <hidapi.h>

#include "inkshape/host/pen/device_access.h"
#include "inkshape/host/hidapi/uclogic_init.h"
#include "inkshape/host/hidapi/usb_control.h"
#include "inkshape/util/text_file.h"

namespace inkshape::host {
namespace {

constexpr std::uint16_t kDigitizersPage = 0x0D;
constexpr std::uint16_t kWacomDigitizersPage = 0xFF0D;

std::string narrow(const wchar_t* w) {
  if (!w) return {};
  std::string out;
  for (; *w; ++w) out += (*w >= 0x20 && *w < 0x7F) ? static_cast<char>(*w) : '?';
  return out;
}

// hidapi initializes itself on first use; hid_init here makes a failure visible as an error.
Expected<void> ensure_hidapi() {
  if (hid_init() != 0) return make_error("hidapi: cannot initialize: " + narrow(hid_error(nullptr)));
  return Ok{};
}

DeviceInfo info_from(const hid_device_info& d) {
  DeviceInfo info;
  info.path = d.path ? d.path : "";
  info.vendor_id = d.vendor_id;
  info.product_id = d.product_id;
  info.interface = d.interface_number;
  const std::string m = narrow(d.manufacturer_string), p = narrow(d.product_string);
  info.name = m.empty() ? p : (p.empty() ? m : m + " " + p);
  return info;
}

}  // namespace

Expected<std::vector<std::uint8_t>> read_sysfs_report_descriptor(const std::string& hidraw_path) {
  const std::string node = std::filesystem::path(hidraw_path).filename().string();
  const std::string sys = "/sys/class/hidraw/" + node + "/device/report_descriptor";
  auto text = util::read_text_file(sys);
  if (!text) return text.error();
  if (text->empty()) return make_error(sys + " is empty");
  return std::vector<std::uint8_t>(text->begin(), text->end());
}

Expected<std::vector<HidDeviceEntry>> enumerate_pen_devices() {
  if (auto s = ensure_hidapi(); !s) return s.error();
  std::vector<HidDeviceEntry> out;
  hid_device_info* list = hid_enumerate(0, 0);
  for (hid_device_info* d = list; d; d = d->next) {
    if (d->usage_page != kDigitizersPage && d->usage_page != kWacomDigitizersPage) continue;
    const DeviceInfo info = info_from(*d);
    out.push_back({info.path, info.name, d->vendor_id, d->product_id, d->usage_page, d->usage, d->interface_number});
  }
  hid_free_enumeration(list);
  return out;
}

Expected<std::unique_ptr<HidPenSource>> HidPenSource::open(const HidOpenOptions& options) {
  if (auto s = ensure_hidapi(); !s) return s.error();
  auto pens = enumerate_pen_devices();
  if (!pens) return pens.error();
  const HidDeviceEntry* pick = nullptr;
  for (const HidDeviceEntry& e : *pens) {
    if (options.path && e.path != *options.path) continue;
    if (options.vendor_id && (e.vendor_id != *options.vendor_id || e.product_id != *options.product_id)) continue;
    pick = &e;
    break;
  }
  std::string path;
  DeviceInfo info;
  if (pick) {
    path = pick->path;
    info.name = pick->name;
    info.vendor_id = pick->vendor_id;
    info.product_id = pick->product_id;
    info.interface = pick->interface;
  } else if (options.path) {
    path = *options.path;  // a node enumeration did not call a pen (vendor interface): open it anyway
  } else {
    char vp[16];
    std::snprintf(vp, sizeof vp, "%04x:%04x", options.vendor_id.value_or(0), options.product_id.value_or(0));
    return make_error(pens->empty() ? std::string("no pen tablet found")
                                    : std::string("no pen tablet ") + vp + " found");
  }
  hid_device* h = hid_open_path(path.c_str());
  if (!h) {
    if (const DeviceAccess access = device_access(path); !access.ok)
      return make_error(access.problem + "\n  fix: " + access.fix);
    return make_error("cannot open " + path + ": " + narrow(hid_error(nullptr)));
  }
  info.path = path;
  if (auto bytes = read_sysfs_report_descriptor(path)) {
    info.report_descriptor = std::move(*bytes);
  } else if (info.vendor_id) {
    auto usb = open_usb_control(info.vendor_id, info.product_id);
    if (usb) {
      if (auto rd = (*usb)->report_descriptor(info.interface < 0 ? 0 : info.interface))
        info.report_descriptor = std::move(*rd);
    }
  }
  if (info.report_descriptor.empty()) {
    hid_close(h);
    return make_error("cannot read the report descriptor of " + path + " (neither sysfs nor libusb)");
  }
  const Expected<void> init = initialize_uclogic_device(info, options.quirks, open_usb_control);
  HidOpenOptions o = options;
  o.vendor_id = info.vendor_id;
  o.product_id = info.product_id;
  auto source = std::unique_ptr<HidPenSource>(new HidPenSource(h, std::move(info), o));
  if (!init) source->init_warning_ = init.error().message;
  return source;
}

HidPenSource::HidPenSource(hid_device_* handle, DeviceInfo info, HidOpenOptions options)
    : handle_(handle), options_(std::move(options)), start_(std::chrono::steady_clock::now()) {
  devices_.push_back(std::move(info));
}

HidPenSource::~HidPenSource() {
  if (handle_) hid_close(handle_);
}

bool HidPenSource::try_reopen() {
  hid_device_info* list = hid_enumerate(devices_[0].vendor_id, devices_[0].product_id);
  std::string path;
  for (hid_device_info* d = list; d; d = d->next)
    if (d->interface_number == devices_[0].interface && d->path) {
      path = d->path;
      break;
    }
  hid_free_enumeration(list);
  if (path.empty()) return false;
  handle_ = hid_open_path(path.c_str());
  if (!handle_) return false;
  devices_[0].path = path;
  // A replugged UC-Logic tablet is back in firmware mode: initialize it again.
  const Expected<void> init = initialize_uclogic_device(devices_[0], options_.quirks, open_usb_control);
  init_warning_ = init ? std::string() : init.error().message;
  return true;
}

ReadResult HidPenSource::read(int timeout_ms) {
  ReadResult r;
  if (!handle_) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_poll_ >= std::chrono::milliseconds(options_.reopen_poll_ms)) {
      last_poll_ = now;
      if (try_reopen()) {
        r.status = ReadResult::Kind::device_added;
        r.message = devices_[0].path;
        return r;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(
        timeout_ms < 0 ? options_.reopen_poll_ms : std::min(timeout_ms, options_.reopen_poll_ms)));
    r.status = ReadResult::Kind::timeout;
    return r;
  }
  std::uint8_t buf[4096];
  const int n = hid_read_timeout(handle_, buf, sizeof buf, timeout_ms);
  if (n < 0) {
    r.status = ReadResult::Kind::device_lost;
    r.message = devices_[0].path + ": " + narrow(hid_error(handle_));
    hid_close(handle_);
    handle_ = nullptr;
    last_poll_ = std::chrono::steady_clock::now();
    return r;
  }
  if (n == 0) return r;
  r.status = ReadResult::Kind::report;
  r.report.t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  r.report.bytes.assign(buf, buf + n);
  return r;
}

}  // namespace inkshape::host
