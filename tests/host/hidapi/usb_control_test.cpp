#include "inkshape/host/hidapi/usb_control.h"

#include <gtest/gtest.h>

namespace inkshape::host {
namespace {

// No machine that runs the tests has this device (the build machines have no USB devices at all):
// opening it is an error that names the VID:PID, or says libusb could not start, never a crash.
TEST(UsbControl, ADeviceThatIsNotConnectedIsAClearError) {
  auto control = open_usb_control(0x1209, 0xfffe);
  ASSERT_FALSE(control);
  const std::string& m = control.error().message;
  EXPECT_TRUE(m == "no USB device 1209:fffe is connected" || m.starts_with("libusb: cannot start: ")) << m;
}

}  // namespace
}  // namespace inkshape::host
