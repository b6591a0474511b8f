#pragma once

#include <vector>

#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/planar_triangulation.h"

namespace inkshape::core {

struct LayerOffsetOptions {
  double step = 1.0;           // depth of one unit of the embedding
  double folded_factor = 3.0;  // its factor on a component that passes behind itself
  double smoothing = 4.0;      // the heat flow's reach, in triangulation spacings (0: none)
};

/// The depth that puts each sheet behind or in front of the others (ours, after the seed's §3.6
/// embedding; docs/contour_surfaces.md §5): step * k * embedding, k = folded_factor on a component
/// of the surface that passes behind itself (the bean's back lobe is the same round body going on,
/// as deep as it is wide), 1 on the others (a body behind another sits just behind it); then one
/// implicit step of heat flow, (M + t K) g' = M g (the finite-element mass and cotangent stiffness
/// in the plane, t = (smoothing * spacing)^2), so that the rims, which have no height of their own,
/// do not stand out on the embedding's kinks in horns and fins. Throws NumericalFailure when the
/// flow's system cannot be solved. `base`, if not empty, is a depth per vertex added before the flow
/// (the rings' planes, component_tilt.h), so that the flow smooths the sum.
std::vector<double> layer_offset(const PlanarTriangulation& triangulation, const Paneling& paneling,
                                 const std::vector<double>& embedding, const LayerOffsetOptions& options = {},
                                 const std::vector<double>& base = {});

/// Per surface vertex, its layer factor: `folded` for a component with a back-facing sheet in front
/// of a front-facing sheet of its own (Paneling::order, away from the contours), 1 for the others.
std::vector<double> layer_factors(const Paneling& paneling, double folded);

}  // namespace inkshape::core
