#include "inkshape/host/hidapi/usb_control.h"

#include <cstdio>
#include <string>

#include <libusb.h>

namespace inkshape::host {
namespace {

std::string vid_pid(std::uint16_t v, std::uint16_t p) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04x:%04x", v, p);
  return buf;
}

class LibusbControl final : public UsbControl {
 public:
  LibusbControl(libusb_context* ctx, libusb_device_handle* h) : ctx_(ctx), handle_(h) {}
  ~LibusbControl() override {
    libusb_close(handle_);
    libusb_exit(ctx_);
  }
  LibusbControl(const LibusbControl&) = delete;
  LibusbControl& operator=(const LibusbControl&) = delete;

  Expected<std::vector<std::uint8_t>> string_descriptor(std::uint8_t index) override {
    std::vector<std::uint8_t> buf(256);
    const int n = libusb_get_string_descriptor(handle_, index, 0x0409, buf.data(), static_cast<int>(buf.size()));
    if (n < 0)
      return make_error("string descriptor " + std::to_string(index) + ": " +
                        libusb_strerror(static_cast<libusb_error>(n)));
    buf.resize(static_cast<std::size_t>(n));
    return buf;
  }

  Expected<std::vector<std::uint8_t>> report_descriptor(int interface) override {
    std::vector<std::uint8_t> buf(4096);
    const int n = libusb_control_transfer(
        handle_,
        static_cast<std::uint8_t>(static_cast<int>(LIBUSB_ENDPOINT_IN) | static_cast<int>(LIBUSB_RECIPIENT_INTERFACE)),
        LIBUSB_REQUEST_GET_DESCRIPTOR, LIBUSB_DT_REPORT << 8, static_cast<std::uint16_t>(interface), buf.data(),
        static_cast<std::uint16_t>(buf.size()), 1000);
    if (n < 0) return make_error(std::string("report descriptor: ") + libusb_strerror(static_cast<libusb_error>(n)));
    buf.resize(static_cast<std::size_t>(n));
    return buf;
  }

 private:
  libusb_context* ctx_;
  libusb_device_handle* handle_;
};

}  // namespace

Expected<std::unique_ptr<UsbControl>> open_usb_control(std::uint16_t vendor_id, std::uint16_t product_id) {
  libusb_context* ctx = nullptr;
  if (const int rc = libusb_init(&ctx); rc != 0)
    return make_error(std::string("libusb: cannot start: ") + libusb_strerror(static_cast<libusb_error>(rc)));
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  libusb_device* found = nullptr;
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) == 0 && d.idVendor == vendor_id && d.idProduct == product_id) {
      found = list[i];
      break;
    }
  }
  libusb_device_handle* handle = nullptr;
  int rc = found ? libusb_open(found, &handle) : LIBUSB_ERROR_NO_DEVICE;
  if (list) libusb_free_device_list(list, 1);
  if (!found) {
    libusb_exit(ctx);
    return make_error("no USB device " + vid_pid(vendor_id, product_id) + " is connected");
  }
  if (rc != 0) {
    libusb_exit(ctx);
    return make_error("cannot open USB device " + vid_pid(vendor_id, product_id) + ": " +
                      libusb_strerror(static_cast<libusb_error>(rc)) + " (check permissions: udev rule or root)");
  }
  return std::unique_ptr<UsbControl>(new LibusbControl(ctx, handle));
}

}  // namespace inkshape::host
