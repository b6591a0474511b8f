#include "inkshape/host/hidapi/uclogic_init.h"

namespace inkshape::host {

Expected<UclogicParams> uclogic_init(UsbControl& usb, UclogicInit protocol) {
  auto raw = usb.string_descriptor(uclogic_params_index(protocol));
  if (!raw) return make_error("uclogic init: " + raw.error().message);
  return parse_uclogic_params(*raw, protocol);
}

Expected<void> initialize_uclogic_device(DeviceInfo& device, const std::vector<Quirk>& quirks,
                                         const UsbControlOpener& open_control) {
  device.vendor_params.clear();
  UclogicInit protocol = UclogicInit::none;
  for (const Quirk* q : match_quirks(quirks, device))
    if (q->uclogic != UclogicInit::none) protocol = q->uclogic;
  if (protocol == UclogicInit::none) return Ok{};
  auto usb = open_control(device.vendor_id, device.product_id);
  if (!usb) return make_error("uclogic init of \"" + device.name + "\": " + usb.error().message);
  auto raw = (*usb)->string_descriptor(uclogic_params_index(protocol));
  if (!raw) return make_error("uclogic init of \"" + device.name + "\": " + raw.error().message);
  device.vendor_params = std::move(*raw);
  return Ok{};
}

}  // namespace inkshape::host
