#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/planar_triangulation.h"

namespace inkshape::core {

struct ComponentTiltOptions {
  double max_tilt_degrees = 80;  // the steepest plane looked at (90: seen edge-on)
  double step_degrees = 5;       // the search's grid, refined twice by a tenth around its best
};

/// The plane a component's rims are seen tilted in: depth = -gradient . (x - centre).
struct ComponentTilt {
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // depth per pixel, away from the eye
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double tilt_degrees = 0;
  /// The plane's depth over the drawing's point q (pixels, nearer the eye positive).
  double depth(const Eigen::Vector2d& q) const { return -gradient.dot(q - centre); }
};

/// The tilt of a closed curve set under Brady and Yuille's extremum principle for shape from
/// contour (ours, docs/contour_surfaces.md §5, after the seed's §6.2.2 call for a prior on free-form
/// shapes): the plane in which the loops, lifted from the drawing, are most compact, the sum over
/// loops of area / perimeter^2 largest. An ellipse lifts to the circle it is the view of. The plane
/// is told only up to its mirror image; `gradient` points up the drawing (its far side at the top,
/// an object seen from above), which callers flip where the embedding says otherwise.
ComponentTilt most_compact_tilt(const std::vector<std::vector<Eigen::Vector2d>>& loops,
                                const ComponentTiltOptions& options = {});

/// Per surface vertex, the plane its component is seen tilted in, if the component is a ring: its
/// contour generator has two loops or more (its folds, hidden parts included) and its genus is at
/// most 1 (a torus; a torus nearly edge-on, which the completion folds into a sphere; a dent). A
/// ring's rims are near-planar curves, and a ring drawn as an ellipse is a round ring tilted. A body
/// with one rim is not flattened into a tilted disc, and a surface of genus 2 is long by nature (its
/// outline is no view of a circle); those get the flat plane. Of the plane's two mirror images, the
/// one that agrees with the embedding (the layers in front nearer the eye), or seen from above
/// where the embedding does not tell.
std::vector<ComponentTilt> ring_tilts(const PlanarTriangulation& triangulation, const Paneling& paneling,
                                      const std::vector<double>& embedding, const ComponentTiltOptions& options = {});

}  // namespace inkshape::core
