#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "inkshape/host/pen/device_info.h"
#include "inkshape/host/pen/normalizer.h"
#include "inkshape/host/pen/proximity_tracker.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/host/hid/report_decoder.h"
#include "inkshape/host/pen/stroke_builder.h"
#include "inkshape/util/expected.h"

namespace inkshape::host {

/// Counts of what a pipeline has seen.
struct PipelineStats {
  std::size_t reports = 0;        // every report fed
  std::size_t pen_reports = 0;    // decoded as pen data
  std::size_t other_reports = 0;  // other report IDs, pad and wheel reports
  std::size_t bad_reports = 0;    // too short for their layout
};

/// The layout and normalizer settings a device gets after its quirks (shared by `info`).
struct ResolvedDevice {
  PenLayout layout;
  NormalizerConfig config;
  std::vector<std::string> quirks_applied;
  UclogicInit uclogic = UclogicInit::none;
  std::optional<InRangeMode> in_range_mode;  // from a quirk; else detected (proximity_tracker.h)
};
Expected<ResolvedDevice> resolve_device(const DeviceInfo& device, const std::vector<Quirk>& quirks,
                                        const NormalizerConfig& config);

/// The whole host path for one device: descriptor (or a quirk's replacement) -> pen discovery ->
/// quirks -> ReportDecoder -> ProximityTracker -> Normalizer -> StrokeBuilder. Raw reports in,
/// stroke events out.
class PenPipeline {
 public:
  /// Builds the pipeline for a device. Errors when the device has no descriptor and no quirk
  /// layout, when the descriptor is malformed, or when it holds no pen.
  static Expected<PenPipeline> create(const DeviceInfo& device, const std::vector<Quirk>& quirks,
                                      const NormalizerConfig& config);

  /// Builds the pipeline from a device already resolved (its layout and settings after quirks).
  static PenPipeline from_resolved(ResolvedDevice resolved);

  /// Feeds one input report received at `t` seconds. A malformed report is counted and reported
  /// as an error; the pipeline's state is untouched by it.
  Expected<void> feed(std::span<const std::uint8_t> report, double t, std::vector<StrokeEvent>& out);

  /// The device is gone: a stroke in progress is cancelled.
  void device_lost(std::vector<StrokeEvent>& out) { builder_.device_lost(out); }

  const PenLayout& layout() const { return decoder_.layout(); }
  const Normalizer& normalizer() const { return normalizer_; }
  const ProximityTracker& proximity() const { return proximity_; }
  const PipelineStats& stats() const { return stats_; }
  /// Names of the quirks applied, for `info` and logs.
  const std::vector<std::string>& quirks_applied() const { return quirks_applied_; }

 private:
  PenPipeline(PenLayout layout, const NormalizerConfig& config, std::vector<std::string> applied,
              std::optional<InRangeMode> in_range_mode);

  ReportDecoder decoder_;
  ProximityTracker proximity_;
  Normalizer normalizer_;
  StrokeBuilder builder_;
  PipelineStats stats_;
  std::vector<std::string> quirks_applied_;
};

}  // namespace inkshape::host
