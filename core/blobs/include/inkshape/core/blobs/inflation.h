#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/implicit/variational_implicit.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// Where inflation puts the constraints that lift the surface off the drawing plane (seed §4.3.1).
enum class DepthMethod {
  centroid,          // (1) two plus points at the centroid, z = +-depth_constant
  width,             // (2) the same at z = +-depth_constant * width (the seed's choice, the default)
  contour_copies,    // (3) plus points on two copies of the contour at z = +-copies_factor * width
  curvature_copies,  // the seed's proposed improvement (Figure 4.8): zero points on two copies of
                     // the contour moved inward by curvature, at z = +-copies_factor * width
};

struct InflationOptions {
  double resample_px = 15.0;  // Igarashi's resampling distance (seed §4.3.1)
  double plus_offset = 0.05;  // plus points this far outward along the 2D normals (world units)
  DepthMethod depth = DepthMethod::width;
  double depth_constant = 1.5;  // methods (1) and (2)
  double copies_factor = 0.8;   // methods (3) and curvature_copies
  /// An open stroke is closed when its ends are at most this far apart (canvas px) or within this
  /// fraction of its length; farther apart it is an error.
  double close_gap_px = 60.0;
  double close_gap_fraction = 0.2;
  /// The smallest stroke (its bounding box's longer side, canvas px) that makes a blob: at 3 px the
  /// polygonizer's finest cell leaves a few dozen triangles, below it none.
  double min_size_px = 4.0;
  /// The most points the outline is resampled to: a stroke far longer than the canvas is sampled
  /// more coarsely (a point 10^6 px off made 500,000 points and a crossing test that took 52 s;
  /// found by fuzzing). An outline on a 1024 px canvas has at most about 250.
  std::size_t max_points = 2048;
  /// Pressure shapes blobs (opt-in; off is the seed's behaviour): the depth constraints of every
  /// method are scaled by pressure_depth_scale(stroke), so a stroke drawn lightly makes a flatter
  /// blob and one drawn hard a rounder one, with the same silhouette.
  bool pressure_depth = false;
};

/// A closed stroke made ready for inflation.
struct InflationInput {
  std::vector<Eigen::Vector2d> contour;                // view-plane coordinates (world units, y up), counter-clockwise
  double width = 0.0;                                  // the seed's width measure, world units
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // area centroid, view plane
  double depth_scale = 1.0;                            // InflationOptions::pressure_depth
};

/// The depth factor of a stroke's mean pressure p (each point's clamped to [0, 1]): 0.4 + 1.2 p,
/// so the middle of the range, 0.5, is the seed's depth, a feather-light stroke 0.4 of it and
/// the hardest 1.6 (docs/implicit_surfaces.md §6). Linear, so that equal steps of pressure are equal
/// steps of depth; the bounds keep a light blob a blob, not a coin, and a hard one no taller than
/// the seed's roundest method.
double pressure_depth_scale(const Stroke& stroke);

/// Resamples, closes and orients a stroke drawn in `view`. Throws InvalidInput for a stroke
/// smaller than min_size_px (naming both sizes), one with fewer than 3 distinct points, one that encloses no area, one
/// whose ends are too far apart to close, or one that crosses itself (an overshoot where the ends cross is trimmed, not
/// an error).
InflationInput prepare_inflation(const Stroke& stroke, const View& view, const InflationOptions& options);

/// The zero and plus constraints of seed §4.3.1 for a prepared stroke, in world coordinates: the
/// contour lies on the plane through the origin normal to the view.
std::vector<Constraint> inflation_constraints(const InflationInput& input, const View& view,
                                              const InflationOptions& options);

}  // namespace inkshape::core
