#include "inkshape/host/daemon/daemon_setup.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace inkshape::host {

Expected<DaemonSetup> daemon_setup(const DaemonOptions& o) {
  DaemonSetup s;
  int w = 0, h = 0;
  if (std::sscanf(o.canvas.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16) return make_error("--canvas needs WxH");
  s.session.canvas = {w, h};
  s.session.blobs.inflation.pressure_depth = o.pressure_depth;
  const auto b = parse_button_action(o.barrel), sb = parse_button_action(o.secondary_barrel);
  if (!b || !sb) return make_error("button actions are none, drag, undo, redo, next_mode, complete or next_alternative");
  s.gestures.barrel = *b;
  s.gestures.secondary_barrel = *sb;
  const std::optional<core::Mode> mode = core::parse_mode(o.mode);
  if (!mode) return make_error("--mode is blobs, contour or curves");
  s.mode = *mode;
  s.normalizer.canvas = {w, h};
  s.normalizer.active_area = o.active_area;
  s.normalizer.curve = o.pressure_curve;
  auto quirks = load_quirks_dir(o.quirks_dir.empty() ? default_quirks_dir() : o.quirks_dir);
  if (!quirks) return quirks.error();
  s.quirks = std::move(*quirks);
  long tick_ms = o.idle_reset_s > 0 ? std::clamp(static_cast<long>(o.idle_reset_s * 250), 50L, 1000L) : 60'000L;
  if (o.complete_after_s > 0)
    tick_ms = std::min(tick_ms, std::clamp(static_cast<long>(o.complete_after_s * 250), 20L, 1000L));
  s.tick = std::chrono::milliseconds(tick_ms);
  if (!o.export_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.export_dir, ec);
    if (ec) return make_error("cannot create export folder " + o.export_dir + ": " + ec.message());
  }
  return s;
}

}  // namespace inkshape::host
