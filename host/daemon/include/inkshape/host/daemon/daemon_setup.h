#pragma once

#include <chrono>
#include <vector>

#include "inkshape/core/scene/session.h"
#include "inkshape/host/daemon/daemon.h"
#include "inkshape/host/pen/normalizer.h"
#include "inkshape/host/pen/pen_gestures.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// What the daemon's options make: the session's options and first mode, the pen path's
/// configuration and quirks, and how often the model thread looks at the clock.
struct DaemonSetup {
  core::SessionOptions session;
  core::Mode mode = core::Mode::blobs;
  NormalizerConfig normalizer;
  GestureConfig gestures;
  std::vector<Quirk> quirks;
  /// Between work: often enough for complete_after_s and idle_reset_s (a quarter of each), else a
  /// minute.
  std::chrono::milliseconds tick{60'000};
};

/// Checks and reads the options (README, inkshaped), and makes the export folder: an error names
/// the option that is wrong, or why the folder cannot be made.
Expected<DaemonSetup> daemon_setup(const DaemonOptions& o);

}  // namespace inkshape::host
