#pragma once

#include <optional>
#include <string>
#include <vector>

#include "inkshape/core/sketch/sketch.h"
#include "inkshape/host/pen/device_info.h"
#include "inkshape/host/pen/pen_pipeline.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/host/recordings/recording.h"

namespace inkshape::replay {

struct DecodeOptions {
  host::NormalizerConfig normalizer;
  std::vector<host::Quirk> quirks;
  /// The devices' identity as the trace should be read (descriptor, VID:PID).
  host::RecordedDeviceOverrides overrides;
};

/// What decoding did with one device of a recording.
struct DeviceDecode {
  host::DeviceInfo info;
  std::string error;  // why no pipeline could be built (no pen, bad descriptor); empty when decoded
  std::optional<host::ResolvedDevice> resolved;
  host::PipelineStats stats;
  std::size_t strokes = 0;
  std::size_t cancelled = 0;
  /// How the In Range bit was read: "normal", "inverted (detected)", "inverted (quirk)", ...
  std::string in_range_mode;
  std::vector<std::string> report_errors;  // the first few malformed reports, with their lines
};

struct TraceDecode {
  core::Sketch sketch;
  std::vector<DeviceDecode> devices;
  std::size_t pen_devices() const;
};

/// Runs the whole host pipeline over a recording: every device with a pen gets its own
/// PenPipeline; finished strokes of all of them are collected in time order as a sketch.
TraceDecode decode_trace(const host::Recording& rec, const DecodeOptions& options);

}  // namespace inkshape::replay
