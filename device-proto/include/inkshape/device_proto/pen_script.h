#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "inkshape/device_proto/firmware.h"

namespace inkshape::device_proto {

/// One stretch of a scripted pen path: the pen moves in a straight line from `from` to `to`
/// (plus `bump_mm` of sideways bulge, 4u(1-u) along y) while its pressure and tilt ramp linearly.
struct ScriptSegment {
  std::uint32_t duration_ms = 0;
  float from_x = 0, from_y = 0, to_x = 0, to_y = 0;  // mm on the active area
  float height_mm = 100;                             // <= 0 touching; above the proximity range: away
  float pressure_from = 0, pressure_to = 0;
  float tilt_x_from = 0, tilt_x_to = 0, tilt_y_from = 0, tilt_y_to = 0;
  float bump_mm = 0;
  bool barrel = false, secondary_barrel = false, eraser_end = false;
};

/// The demonstration script the emulated tablet draws (docs/serial_link.md §4): approach, an
/// arched stroke with rising and falling pressure, a barrel click while hovering, a stroke with
/// the barrel held, leaving; the eraser end in and a stroke with it; a closed square loop with
/// the secondary barrel clicked before it.
std::span<const ScriptSegment> demo_script();

/// The pen at `t_us` into a script (the last segment's end state past its end).
PenState script_pen_at(std::span<const ScriptSegment> script, std::uint32_t t_us);
/// The script's length in microseconds.
std::uint32_t script_duration_us(std::span<const ScriptSegment> script);

/// The scripted sensor front-end (a SensorFrontEnd): what a digitizer's scan would deliver for
/// the script, one reading per report period, from when it is restarted.
class ScriptedPen {
 public:
  explicit ScriptedPen(std::span<const ScriptSegment> script = demo_script())
      : script_(script), duration_us_(script_duration_us(script)) {}

  /// Starts the script over, read every `period_us` from now on.
  void restart(std::uint32_t period_us);
  /// Changes the period without restarting (the host set a new report rate).
  void set_period(std::uint32_t period_us) { period_us_ = period_us; }
  /// The next reading; false once the script is over.
  bool scan(PenState& out);

 private:
  std::span<const ScriptSegment> script_;
  std::uint32_t period_us_ = 5000;
  std::uint32_t t_us_ = 0;
  std::uint32_t duration_us_ = 0;
  std::size_t segment_ = 0;  // the segment t_us_ is in: time only moves forward
  std::uint32_t segment_start_us_ = 0;
};

}  // namespace inkshape::device_proto
