#pragma once

#include <optional>
#include <string>
#include <vector>

#include "inkshape/core/sketch/sketch.h"
#include "inkshape/host/device_info.h"
#include "inkshape/host/pen_pipeline.h"
#include "inkshape/host/quirks.h"
#include "inkshape/replay/recording.h"

namespace inkshape::replay {

struct DecodeOptions {
  host::NormalizerConfig normalizer;
  std::vector<host::Quirk> quirks;
  /// Replaces every device's descriptor (usbhid-dump captures of one interface, traces without R:).
  std::optional<std::vector<std::uint8_t>> descriptor;
  /// Sets VID:PID where the trace has none (usbhid-dump), so that quirks can match.
  std::optional<std::uint16_t> vendor_id, product_id;
};

/// What decoding did with one device of a recording.
struct DeviceDecode {
  host::DeviceInfo info;
  std::string error;  // why no pipeline could be built (no pen, bad descriptor); empty when decoded
  std::optional<host::ResolvedDevice> resolved;
  host::PipelineStats stats;
  std::size_t strokes = 0;
  std::size_t cancelled = 0;
  std::vector<std::string> report_errors;  // the first few malformed reports, with their lines
};

struct TraceDecode {
  core::Sketch sketch;
  std::vector<DeviceDecode> devices;
  std::size_t pen_devices() const;
};

/// The DeviceInfo of device `index` of a recording, with the options' overrides applied.
host::DeviceInfo device_info(const Recording& rec, std::size_t index, const DecodeOptions& options);

/// Runs the whole host pipeline over a recording: every device with a pen gets its own
/// PenPipeline; finished strokes of all of them are collected in time order as a sketch.
TraceDecode decode_trace(const Recording& rec, const DecodeOptions& options);

}  // namespace inkshape::replay
