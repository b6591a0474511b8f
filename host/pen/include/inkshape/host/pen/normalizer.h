#pragma once

#include <optional>

#include "inkshape/core/sketch/sketch.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/host/pen/canvas_mapping.h"
#include "inkshape/host/hid/pen_layout.h"
#include "inkshape/host/pen/pressure_curve.h"
#include "inkshape/host/hid/report_decoder.h"

namespace inkshape::host {

/// A pen sample in canvas terms: what the StrokeBuilder consumes.
struct PenSample {
  double t = 0;                   // seconds, monotonic
  double x = 0, y = 0;            // canvas pixels, clamped to the canvas
  double pressure = 0;            // 0..1 after offset and curve; 0 when not in contact
  double tilt_x = 0, tilt_y = 0;  // degrees
  bool in_range = false;
  bool contact = false;
  bool barrel = false, secondary_barrel = false;
  core::Tool tool = core::Tool::pen;
};

struct NormalizerConfig {
  core::Canvas canvas;
  /// Part of the tablet to use, in the tablet's units (mm when known); whole tablet by default.
  std::optional<TabletArea> active_area;
  PressureCurve curve;
  /// Contact hysteresis on normalized pressure (libinput's defaults: down at 5 %, up at 1 %).
  double contact_down = 0.05;
  double contact_up = 0.01;
  /// A fixed pressure offset in logical units (worn nib); when unset it is detected while hovering.
  std::optional<std::int64_t> pressure_offset;
  bool swap_axes = false, invert_x = false, invert_y = false;
};

/// Turns decoded reports into canvas samples: position through the CanvasMapping, pressure
/// through offset and curve, contact with hysteresis, proximity, tool, monotonic time.
class Normalizer {
 public:
  Normalizer(const PenLayout& layout, const NormalizerConfig& config);

  /// Normalizes one report decoded with `layout` (the one given at construction).
  PenSample normalize(const DecodedPenReport& report, double t);

  /// The tablet's extent in its units (mm when the descriptor or a quirk says so).
  TabletArea tablet_area() const { return tablet_; }
  bool tablet_in_mm() const { return in_mm_; }
  const CanvasMapping& mapping() const { return mapping_; }
  std::int64_t pressure_offset() const { return offset_; }

 private:
  struct Ranges {
    double x_min = 0, x_span = 1, y_min = 0, y_span = 1;
    double p_min = 0, p_max = 0;
    bool has_pressure = false, has_tip = false, has_tilt = false, has_eraser = false;
    double tilt_scale_x = 1, tilt_offset_x = 0, tilt_scale_y = 1, tilt_offset_y = 0;
  };
  void place(const DecodedPenReport& rep, const Ranges& r, PenSample& s) const;
  double pressure(const DecodedPenReport& rep, const Ranges& r, bool switch_down);
  void update_contact(const Ranges& r, bool switch_down, double& p);
  NormalizerConfig config_;
  std::vector<Ranges> ranges_;
  TabletArea tablet_;
  bool in_mm_ = false;
  CanvasMapping mapping_;
  std::int64_t offset_ = 0;
  bool offset_fixed_ = false;
  bool offset_seen_ = false;
  bool in_range_ = false;
  bool approaching_ = false;  // in range and not yet touched since proximity-in
  bool contact_ = false;
  double last_t_ = 0;
  bool have_t_ = false;
};

/// The tablet extent a layout declares: physical millimetres when the descriptor gives them for
/// both axes, else logical units. `in_mm` tells which.
TabletArea tablet_extent(const PenLayout& layout, bool* in_mm);

}  // namespace inkshape::host
