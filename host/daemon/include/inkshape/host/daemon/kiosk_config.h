#pragma once

#include <string>
#include <string_view>

#include "inkshape/host/daemon/inkshaped_options.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// Applies a kiosk config (README "Kiosks"): `key = value` lines and `#` comments, the keys the
/// long option names of inkshaped (and the viewer's `fullscreen`, checked here so that a typo is
/// an error). Errors name `origin`, the line and what is wrong; options already applied stay.
Expected<void> apply_kiosk_config(std::string_view text, const std::string& origin, InkshapedOptions& options);

/// Reads the config file at `path` and applies it; a file that cannot be read is an error.
Expected<void> apply_kiosk_config_file(const std::string& path, InkshapedOptions& options);

}  // namespace inkshape::host
