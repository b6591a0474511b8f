#pragma once

#include <vector>

#include "inkshape/core/sketch/sketch.h"
#include "inkshape/host/recordings/recording.h"

namespace inkshape::replay {

struct SynthOptions {
  std::uint16_t rate_hz = 200;
  double speed_px_per_s = 600;  // pen speed along strokes without timestamps
  double approach_s = 0.08;     // hover descent before contact
  double lift_s = 0.08;         // rise after lift-off
  double away_s = 0.25;         // out of range between strokes
  /// Strokes (0-based) drawn with the barrel button held from the approach to the lift: drags.
  std::vector<std::size_t> barrel_strokes;
};

/// A natural pressure profile for strokes drawn without pressure: a quick rise, a plateau and a
/// release, at fraction `u` in [0,1] of the stroke.
double default_pressure(double u);

/// Drives the device-proto firmware model along a sketch's strokes (hover approach, contact with
/// the stroke's pressure or default_pressure, lift-off, out of proximity) and records what it
/// sends: a trace with the reference tablet's descriptor. Throws core::InvalidInput for a stroke
/// with no points or a barrel stroke that does not exist.
host::Recording synthesize_trace(const core::Sketch& sketch, const SynthOptions& options = {});

}  // namespace inkshape::replay
