#pragma once

// The strokes a pen script draws, worked out from the script itself (not from any decoder), and
// the check that decoded strokes are those: the oracle of the firmware-to-host tests.

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "inkshape/core/sketch/stroke.h"
#include "inkshape/device_proto/pen_script.h"
#include "inkshape/host/pen/stroke_builder.h"

namespace inkshape::test {

/// The canvas the tests map the 200 x 125 mm tablet onto: 8 px per mm exactly.
inline constexpr int kScriptCanvasWidth = 1600;
inline constexpr int kScriptCanvasHeight = 1000;
inline constexpr double kPxPerMm = 8.0;

struct ScriptedStroke {
  core::Tool tool = core::Tool::pen;
  std::vector<device_proto::PenState> samples;  // one per report period, in contact
};

/// The script read every `period_us`, cut into its contact runs (touching with some pressure).
inline std::vector<ScriptedStroke> scripted_strokes(std::span<const device_proto::ScriptSegment> script,
                                                    std::uint32_t period_us) {
  std::vector<ScriptedStroke> out;
  bool in_contact = false;
  const std::uint32_t end = device_proto::script_duration_us(script);
  for (std::uint32_t t = 0; t < end; t += period_us) {
    const device_proto::PenState p = device_proto::script_pen_at(script, t);
    const bool contact = p.height_mm <= 0 && p.pressure > 0;
    if (contact && !in_contact) out.push_back({p.eraser_end ? core::Tool::eraser : core::Tool::pen, {}});
    if (contact) out.back().samples.push_back(p);
    in_contact = contact;
  }
  return out;
}

/// Button presses and releases, stroke beginnings and ends, in the order a script makes them:
/// "b+" "b-" barrel, "s+" "s-" secondary barrel, "[" began, "]" ended.
inline std::vector<std::string> scripted_events(std::span<const device_proto::ScriptSegment> script,
                                                std::uint32_t period_us) {
  std::vector<std::string> out;
  device_proto::PenState last;
  bool contact_before = false;
  const std::uint32_t end = device_proto::script_duration_us(script);
  for (std::uint32_t t = 0; t < end; t += period_us) {
    const device_proto::PenState p = device_proto::script_pen_at(script, t);
    const bool in_range = p.height_mm <= 10;
    const bool contact = p.height_mm <= 0 && p.pressure > 0;
    const bool barrel = in_range && p.barrel, secondary = in_range && p.secondary_barrel;
    if (barrel != (last.height_mm <= 10 && last.barrel)) out.push_back(barrel ? "b+" : "b-");
    if (secondary != (last.height_mm <= 10 && last.secondary_barrel)) out.push_back(secondary ? "s+" : "s-");
    if (contact != contact_before) out.push_back(contact ? "[" : "]");
    contact_before = contact;
    last = p;
  }
  return out;
}

/// The same events as a stroke builder gave them.
inline std::vector<std::string> event_names(const std::vector<host::StrokeEvent>& events) {
  std::vector<std::string> out;
  using T = host::StrokeEvent::Type;
  for (const host::StrokeEvent& e : events) {
    const char* button = e.button == host::PenButton::barrel ? "b" : "s";
    if (e.type == T::began) out.push_back("[");
    if (e.type == T::ended || e.type == T::cancelled) out.push_back("]");
    if (e.type == T::button_pressed) out.push_back(std::string(button) + "+");
    if (e.type == T::button_released) out.push_back(std::string(button) + "-");
  }
  return out;
}

/// A decoded stroke is its scripted run: the same tool, each point within 0.5 canvas px of the
/// script's pen at the same report and its pressure within 1/4096, no report skipped in between;
/// the tip switch's debouncing may cost up to three reports at either end.
inline void expect_stroke_is_scripted(const core::Stroke& got, const ScriptedStroke& want, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(got.tool, want.tool);
  ASSERT_FALSE(got.points.empty());
  ASSERT_LE(got.points.size(), want.samples.size());
  EXPECT_GE(got.points.size() + 6, want.samples.size());
  auto distance = [](const core::StrokePoint& p, const device_proto::PenState& s) {
    return std::hypot(p.x - s.x_mm * kPxPerMm, p.y - s.y_mm * kPxPerMm);
  };
  std::size_t k0 = 0;
  for (std::size_t k = 1; k < 4 && k + got.points.size() <= want.samples.size(); ++k)
    if (distance(got.points[0], want.samples[k]) < distance(got.points[0], want.samples[k0])) k0 = k;
  for (std::size_t j = 0; j < got.points.size() && k0 + j < want.samples.size(); ++j) {
    ASSERT_LE(distance(got.points[j], want.samples[k0 + j]), 0.5) << "point " << j;
    ASSERT_NEAR(got.points[j].pressure, want.samples[k0 + j].pressure, 1.0 / 4096) << "point " << j;
  }
}

}  // namespace inkshape::test
