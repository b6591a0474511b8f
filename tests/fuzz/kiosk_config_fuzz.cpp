// libFuzzer target: kiosk configs (README "Kiosks") through inkshaped's reader and then the
// daemon's own checks of the options they give (daemon_setup): either is an error naming the line
// or the option, never a crash. The export and quirks folders are left out of the check, so that
// no input makes folders.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "inkshape/host/daemon/daemon_setup.h"
#include "inkshape/host/daemon/kiosk_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace inkshape::host;
  InkshapedOptions options;
  if (!apply_kiosk_config(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.conf", options))
    return 0;
  options.export_dir.clear();
  options.quirks_dir = INKSHAPE_FUZZ_QUIRKS_DIR;
  (void)daemon_setup(options);
  return 0;
}
