#include "inkshape/host/hid/uclogic_params.h"

namespace inkshape::host {
namespace {

bool is_utf16_text(std::span<const std::uint8_t> d) {
  if (d.size() < 4 || d.size() % 2 != 0) return false;
  for (std::size_t i = 2; i + 1 < d.size(); i += 2) {
    const unsigned c = d[i] | (d[i + 1] << 8);
    if (c == 0) continue;
    if (c < 0x20 || c > 0x7E) return false;
  }
  return true;
}

}  // namespace

Expected<UclogicParams> parse_uclogic_params(std::span<const std::uint8_t> d, UclogicInit protocol) {
  if (protocol == UclogicInit::none) return make_error("uclogic: no protocol given");
  const char* which = protocol == UclogicInit::v1 ? "string descriptor 0x64" : "string descriptor 0xC8";
  if (d.size() < 2 || d[1] != 0x03) return make_error(std::string("uclogic: ") + which + " is not a string descriptor");
  if (d[0] != d.size())
    return make_error(std::string("uclogic: ") + which + " declares " + std::to_string(d[0]) + " bytes but has " +
                      std::to_string(d.size()));
  if (is_utf16_text(d))
    return make_error(std::string("uclogic: ") + which + " holds only text: the tablet does not speak this protocol");
  auto le16 = [&](std::size_t at) { return static_cast<std::uint32_t>(d[at] | (d[at + 1] << 8)); };
  UclogicParams p;
  p.protocol = protocol;
  if (protocol == UclogicInit::v1) {
    if (d.size() < 12)
      return make_error("uclogic: string descriptor 0x64 is too short for v1 parameters (" + std::to_string(d.size()) +
                        " bytes, need 12)");
    p.x_max = le16(2);
    p.y_max = le16(4);
    p.pressure_max = static_cast<std::uint16_t>(le16(8));
    p.resolution_lpi = static_cast<std::uint16_t>(le16(10));
  } else {
    // hid-uclogic accepts 18 to 32 bytes for v2.
    if (d.size() < 18)
      return make_error("uclogic: string descriptor 0xC8 is too short for v2 parameters (" + std::to_string(d.size()) +
                        " bytes, need 18)");
    p.x_max = le16(2) | static_cast<std::uint32_t>(d[4]) << 16;
    p.y_max = le16(5) | static_cast<std::uint32_t>(d[7]) << 16;
    p.pressure_max = static_cast<std::uint16_t>(le16(8));
    p.resolution_lpi = static_cast<std::uint16_t>(le16(10));
  }
  if (p.x_max == 0 || p.y_max == 0 || p.pressure_max == 0)
    return make_error(std::string("uclogic: ") + which + " gives a zero range");
  return p;
}

std::uint8_t uclogic_params_index(UclogicInit protocol) { return protocol == UclogicInit::v1 ? 0x64 : 0xC8; }

void apply_uclogic_params(const UclogicParams& p, PenLayout& layout) {
  for (PenReportLayout& r : layout.reports) {
    if (r.x) {
      r.x->logical_max = p.x_max;
    }
    if (r.y) {
      r.y->logical_max = p.y_max;
    }
    if (r.pressure) r.pressure->logical_max = p.pressure_max;
    if (p.resolution_lpi && r.x && r.y) {
      r.x->physical_min = 0.0;
      r.x->physical_max = p.width_mm();
      r.y->physical_min = 0.0;
      r.y->physical_max = p.height_mm();
    }
  }
}

}  // namespace inkshape::host
