#include "inkshape/host/evdev/evdev_reports.h"

#include <cmath>
#include <cstdio>
#include <linux/input-event-codes.h>

namespace inkshape::host {

namespace {

/// Which optional fields the virtual digitizer has: the same answer for the descriptor and for
/// every report, so that both lay the bits out alike.
struct Fields {
  bool tip_and_eraser, in_range, invert, pressure, tilt_x, tilt_y;
  explicit Fields(const EvdevDevice& d)
      : tip_and_eraser(!d.pressure),
        in_range(d.has_tool_keys()),
        invert(d.has_key(BTN_TOOL_RUBBER)),
        pressure(d.pressure.has_value()),
        tilt_x(d.tilt_x.has_value()),
        tilt_y(d.tilt_y.has_value()) {}
};

/// Short items of a report descriptor (HID 1.11 §6.2.2.2), each value in the fewest bytes that
/// hold it as a signed number.
class Items {
 public:
  void add(std::uint8_t tag_and_type, std::int64_t value) {
    const int size = value >= -128 && value <= 127 ? 1 : value >= -32768 && value <= 32767 ? 2 : 4;
    bytes_.push_back(static_cast<std::uint8_t>(tag_and_type | (size == 4 ? 3 : size)));
    for (int i = 0; i < size; ++i) bytes_.push_back(static_cast<std::uint8_t>((value >> (8 * i)) & 0xFF));
  }
  void add0(std::uint8_t tag_and_type) { bytes_.push_back(tag_and_type); }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

constexpr std::uint8_t kUsagePage = 0x04, kLogicalMin = 0x14, kLogicalMax = 0x24, kPhysicalMin = 0x34,
                       kPhysicalMax = 0x44, kUnitExponent = 0x54, kUnit = 0x64, kReportSize = 0x74, kReportCount = 0x94,
                       kUsage = 0x08, kInput = 0x80, kCollection = 0xA0, kEnd = 0xC0;
constexpr std::int64_t kData = 0x02, kConstant = 0x03;

/// One 32-bit axis with its logical and physical range.
void axis(Items& it, std::int64_t usage, const EvdevAxis& a, std::int64_t pmin, std::int64_t pmax, std::int64_t unit,
          int exponent) {
  it.add(kUsage, usage);
  it.add(kLogicalMin, a.minimum);
  it.add(kLogicalMax, a.maximum);
  it.add(kPhysicalMin, pmin);
  it.add(kPhysicalMax, pmax);
  it.add(kUnit, unit);
  it.add(kUnitExponent, exponent & 0xF);
  it.add(kInput, kData);
}

/// X or Y: physical size in hundredths of a millimetre (centimetres, exponent -3) when the
/// resolution is known.
void position(Items& it, std::int64_t usage, const EvdevAxis& a) {
  if (a.resolution <= 0) return axis(it, usage, a, 0, 0, 0, 0);
  auto hundredths = [&](std::int32_t v) { return std::llround(100.0 * v / a.resolution); };
  axis(it, usage, a, hundredths(a.minimum), hundredths(a.maximum), 0x11, -3);
}

/// Tilt in hundredths of a degree (English rotation, exponent -2), as libinput's adjust_tilt.
void tilt(Items& it, std::int64_t usage, const EvdevAxis& a) {
  constexpr double kPi = 3.14159265358979323846;
  if (a.resolution > 0 && a.minimum < 0 && a.maximum > 0) {
    auto centi = [&](std::int32_t v) { return std::llround(100.0 * 180.0 / kPi * v / a.resolution); };
    return axis(it, usage, a, centi(a.minimum), centi(a.maximum), 0x14, -2);
  }
  axis(it, usage, a, -6400, 6400, 0x14, -2);
}

/// The switch byte: Tip, Barrel, Secondary Barrel, Invert, Eraser, In Range, two bits of padding.
void switches(Items& it, const Fields& f) {
  it.add(kLogicalMin, 0);
  it.add(kLogicalMax, 1);
  it.add(kReportSize, 1);
  it.add(kReportCount, 1);
  const std::pair<std::int64_t, bool> bits[] = {
      {0x42, f.tip_and_eraser}, {0x44, true},      {0x5A, true}, {0x3C, f.invert},
      {0x45, f.tip_and_eraser}, {0x32, f.in_range}};
  for (const auto& [usage, present] : bits) {
    if (present) it.add(kUsage, usage);
    it.add(kInput, present ? kData : kConstant);
  }
  it.add(kReportCount, 2);
  it.add(kInput, kConstant);
}

void put32(std::vector<std::uint8_t>& r, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) r.push_back(static_cast<std::uint8_t>((u >> (8 * i)) & 0xFF));
}

}  // namespace

std::vector<std::uint8_t> evdev_report_descriptor(const EvdevDevice& d) {
  const Fields f(d);
  Items it;
  it.add(kUsagePage, 0x0D);
  it.add(kUsage, 0x02);  // Pen
  it.add(kCollection, 0x01);
  it.add(kUsage, 0x20);  // Stylus
  it.add(kCollection, 0x00);
  switches(it, f);
  it.add(kReportSize, 32);
  it.add(kReportCount, 1);
  it.add(kUsagePage, 0x01);
  position(it, 0x30, d.x.value_or(EvdevAxis{0, 1, 0, 0}));
  position(it, 0x31, d.y.value_or(EvdevAxis{0, 1, 0, 0}));
  it.add(kUsagePage, 0x0D);
  if (f.pressure) axis(it, 0x30, *d.pressure, 0, 0, 0, 0);
  if (f.tilt_x) tilt(it, 0x3D, *d.tilt_x);
  if (f.tilt_y) tilt(it, 0x3E, *d.tilt_y);
  it.add0(kEnd);
  it.add0(kEnd);
  return it.take();
}

std::vector<std::uint8_t> evdev_report(const EvdevDevice& d, const EvdevPenFrame& p) {
  const Fields f(d);
  const bool contact = p.touch && p.in_range;
  std::uint8_t bits = 0;
  if (f.tip_and_eraser && contact && !p.rubber) bits |= 1u << 0;
  if (p.barrel && p.in_range) bits |= 1u << 1;
  if (p.secondary_barrel && p.in_range) bits |= 1u << 2;
  if (f.invert && p.rubber && p.in_range) bits |= 1u << 3;
  if (f.tip_and_eraser && contact && p.rubber) bits |= 1u << 4;
  if (f.in_range && p.in_range) bits |= 1u << 5;
  std::vector<std::uint8_t> r{bits};
  put32(r, p.x);
  put32(r, p.y);
  if (f.pressure) put32(r, p.pressure);
  if (f.tilt_x) put32(r, p.tilt_x);
  if (f.tilt_y) put32(r, p.tilt_y);
  return r;
}

DeviceInfo evdev_device_info(const EvdevDevice& d) {
  DeviceInfo info;
  info.name = d.name;
  info.path = d.path;
  info.bus = d.bus;
  info.vendor_id = d.vendor_id;
  info.product_id = d.product_id;
  info.report_descriptor = evdev_report_descriptor(d);
  return info;
}

}  // namespace inkshape::host
