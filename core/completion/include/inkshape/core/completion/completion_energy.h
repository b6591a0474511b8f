#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/geometry/bezier.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// The completion curve between two endpoints (seed §3.4.3, Figure 3.11): from `a` leaving along
/// `da` to `b`, which it reaches coming against `db` (both are the directions a completion leaves
/// its endpoint in); the handles lie 1/3 of the endpoints' distance along the directions.
CubicBezier completion_curve(const Eigen::Vector2d& a, const Eigen::Vector2d& da, const Eigen::Vector2d& b,
                             const Eigen::Vector2d& db);

struct CompletionEnergyOptions {
  int samples = 16;  // segments of the uniform sampling of the curve
  /// Lengths in the exponent are in world units: the canvas width is 6 of them (design
  /// "Coordinates", seed §4.3's 6-unit view), so the energy of a drawing does not depend on the
  /// canvas's pixel size, and e^length stays sensible (a 300 px completion on a 1024 px canvas
  /// weighs e^1.76 = 5.8; in pixels it would be e^300).
  double canvas_width_px = 1024.0;
  double epsilon1 = 0.3;  // endpoint term: 0 below this angle between the tangents (radians)
  double epsilon2 = 2.5;  // 1 up to this one, then growing as e^angle (continuous: e^(angle - eps2))
};

/// The two sums of E_curve over a polyline: its length in world units and its total absolute turning.
struct CurveMeasure {
  double length = 0, turning = 0;
};
CurveMeasure measure_curve(const std::vector<Eigen::Vector2d>& polyline, const CompletionEnergyOptions& options = {});

/// E_curve = exp(sum l_i) * sum |dtheta_i| over a polyline (seed §3.4.3, Figure 3.12).
double curve_energy(const std::vector<Eigen::Vector2d>& polyline, const CompletionEnergyOptions& options = {});

/// E_endpoints from the angle between the tangents at the two ends of the completion (seed §3.4.3):
/// the curve's tangent is `da` at a and -`db` at b.
double endpoint_energy(const Eigen::Vector2d& da, const Eigen::Vector2d& db,
                       const CompletionEnergyOptions& options = {});

/// E = E_curve + E_endpoints of the Bezier completion of a pair of endpoints: inversely related to
/// how likely a hidden contour joins them.
double completion_energy(const Eigen::Vector2d& a, const Eigen::Vector2d& da, const Eigen::Vector2d& b,
                         const Eigen::Vector2d& db, const CompletionEnergyOptions& options = {});

}  // namespace inkshape::core
