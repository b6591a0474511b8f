#include "inkshape/device_proto/report_descriptor.h"

#include "inkshape/device_proto/capabilities_report.h"
#include "inkshape/device_proto/pen_report.h"

namespace inkshape::device_proto {
namespace {

// Items per HID 1.11 §6.2.2; usages from HUT 1.4 (Digitizers page 0x0D, Generic Desktop 0x01).
constexpr std::uint8_t kDescriptor[] = {
    0x05, 0x0D,          // Usage Page (Digitizers)
    0x09, 0x02,          // Usage (Pen)
    0xA1, 0x01,          // Collection (Application)
    0x85, kPenReportId,  //   Report ID (1)
    0x09, 0x20,          //   Usage (Stylus)
    0xA1, 0x00,          //   Collection (Physical)
    0x09, 0x42,          //     Usage (Tip Switch)
    0x09, 0x44,          //     Usage (Barrel Switch)
    0x09, 0x5A,          //     Usage (Secondary Barrel Switch)
    0x09, 0x3C,          //     Usage (Invert)
    0x09, 0x45,          //     Usage (Eraser)
    0x09, 0x32,          //     Usage (In Range)
    0x15, 0x00,          //     Logical Minimum (0)
    0x25, 0x01,          //     Logical Maximum (1)
    0x75, 0x01,          //     Report Size (1)
    0x95, 0x06,          //     Report Count (6)
    0x81, 0x02,          //     Input (Data,Var,Abs)
    0x95, 0x02,          //     Report Count (2)
    0x81, 0x03,          //     Input (Const,Var,Abs): padding
    0x05, 0x01,          //     Usage Page (Generic Desktop)
    0x09, 0x30,          //     Usage (X)
    0x26, 0x00,
    0x7D,        //     Logical Maximum (32000)
    0x35, 0x00,  //     Physical Minimum (0)
    0x46, 0xD0,
    0x07,        //     Physical Maximum (2000)
    0x65, 0x11,  //     Unit (SI Linear: centimetre)
    0x55, 0x0E,  //     Unit Exponent (-2): 2000 x 10^-2 cm = 200 mm
    0x75, 0x10,  //     Report Size (16)
    0x95, 0x01,  //     Report Count (1)
    0x81, 0x02,  //     Input (Data,Var,Abs)
    0x09, 0x31,  //     Usage (Y)
    0x26, 0x20,
    0x4E,  //     Logical Maximum (20000)
    0x46, 0xE2,
    0x04,        //     Physical Maximum (1250): 125 mm
    0x81, 0x02,  //     Input (Data,Var,Abs)
    0x05, 0x0D,  //     Usage Page (Digitizers)
    0x09, 0x30,  //     Usage (Tip Pressure)
    0x26, 0xFF,
    0x1F,                         //     Logical Maximum (8191)
    0x45, 0x00,                   //     Physical Maximum (0): none
    0x65, 0x00,                   //     Unit (None)
    0x55, 0x00,                   //     Unit Exponent (0)
    0x81, 0x02,                   //     Input (Data,Var,Abs)
    0x09, 0x3D,                   //     Usage (X Tilt)
    0x09, 0x3E,                   //     Usage (Y Tilt)
    0x15, 0xC4,                   //     Logical Minimum (-60)
    0x25, 0x3C,                   //     Logical Maximum (60)
    0x35, 0xC4,                   //     Physical Minimum (-60)
    0x45, 0x3C,                   //     Physical Maximum (60)
    0x65, 0x14,                   //     Unit (English Rotation: degrees)
    0x75, 0x08,                   //     Report Size (8)
    0x95, 0x02,                   //     Report Count (2)
    0x81, 0x02,                   //     Input (Data,Var,Abs)
    0xC0,                         //   End Collection
    0x85, kCapabilitiesReportId,  // Report ID (2)
    0x06, 0x00,
    0xFF,        //   Usage Page (Vendor 0xFF00)
    0x09, 0x01,  //   Usage (resolution, units per mm)
    0x09, 0x02,  //   Usage (report rate, Hz)
    0x09, 0x03,  //   Usage (firmware version, major << 8 | minor)
    0x15, 0x00,  //   Logical Minimum (0)
    0x27, 0xFF,
    0xFF, 0x00,
    0x00,        // Logical Maximum (65535)
    0x35, 0x00,  //   Physical Minimum (0)
    0x45, 0x00,  //   Physical Maximum (0)
    0x65, 0x00,  //   Unit (None)
    0x75, 0x10,  //   Report Size (16)
    0x95, 0x03,  //   Report Count (3)
    0xB1, 0x02,  //   Feature (Data,Var,Abs)
    0xC0,        // End Collection
};

}  // namespace

std::span<const std::uint8_t> report_descriptor() { return kDescriptor; }

}  // namespace inkshape::device_proto
