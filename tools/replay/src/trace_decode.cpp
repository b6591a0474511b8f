#include "inkshape/replay/trace_decode.h"

#include <memory>

namespace inkshape::replay {

std::size_t TraceDecode::pen_devices() const {
  std::size_t n = 0;
  for (const DeviceDecode& d : devices) n += d.error.empty() ? 1 : 0;
  return n;
}

TraceDecode decode_trace(const host::Recording& rec, const DecodeOptions& options) {
  TraceDecode out;
  out.sketch.canvas = options.normalizer.canvas;
  out.sketch.mode = core::Mode::blobs;
  std::vector<std::unique_ptr<host::PenPipeline>> pipes;
  for (std::size_t i = 0; i < rec.devices.size(); ++i) {
    DeviceDecode dd;
    dd.info = host::recorded_device_info(rec, i, options.overrides);
    // Resolved once: `info` shows the layout, the pipeline decodes with it.
    auto resolved = host::resolve_device(dd.info, options.quirks, options.normalizer);
    if (resolved) {
      dd.resolved = *resolved;
      pipes.push_back(std::make_unique<host::PenPipeline>(host::PenPipeline::from_resolved(std::move(*resolved))));
    } else {
      dd.error = resolved.error().message;
      pipes.push_back(nullptr);
    }
    out.devices.push_back(std::move(dd));
  }
  std::vector<host::StrokeEvent> events;
  auto collect = [&](DeviceDecode& dd) {
    for (host::StrokeEvent& e : events) {
      if (e.type == host::StrokeEvent::Type::ended) {
        ++dd.strokes;
        out.sketch.strokes.push_back(std::move(e.stroke));
      } else if (e.type == host::StrokeEvent::Type::cancelled) {
        ++dd.cancelled;
      }
    }
    events.clear();
  };
  for (const host::RecordedEvent& e : rec.events) {
    if (e.device >= pipes.size() || !pipes[e.device]) continue;
    DeviceDecode& dd = out.devices[e.device];
    auto s = pipes[e.device]->feed(e.bytes, static_cast<double>(e.time_us) / 1e6, events);
    if (!s && dd.report_errors.size() < 5)
      dd.report_errors.push_back("line " + std::to_string(e.line) + ": " + s.error().message);
    collect(dd);
  }
  for (std::size_t i = 0; i < pipes.size(); ++i) {
    if (!pipes[i]) continue;
    pipes[i]->device_lost(events);  // the trace ended: a stroke still down is cancelled
    collect(out.devices[i]);
    out.devices[i].stats = pipes[i]->stats();
    const host::ProximityTracker& proximity = pipes[i]->proximity();
    const bool quirk = out.devices[i].resolved && out.devices[i].resolved->in_range_mode;
    out.devices[i].in_range_mode =
        std::string(host::in_range_mode_name(proximity.mode())) + (quirk                  ? " (quirk)"
                                                                   : proximity.detected() ? " (detected)"
                                                                                          : "");
  }
  return out;
}

}  // namespace inkshape::replay
