#pragma once

#include <vector>

#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/planar_triangulation.h"

namespace inkshape::core {

struct MassSpringInflationOptions {
  int smoothing_passes = 10;  // Taubin lambda|mu pass pairs before inflating (seed §3.7.1)
  double lambda = 0.33, mu = -0.34;
  double layer_step = 1.0;  // the embedding's unit step, as a fraction of the thickest point's height
  double pressure = 1.0;    // pressure force per unit projected area
  double length = 1.0;      // zero-rest-length spring constant
  int steps = 600;          // relaxation steps
  double min_gap = 0.02;    // the least distance kept between sheets of a stack, fraction of the radius
};

/// The seed's mass-spring inflation (§3.7.1): Taubin smoothing of the embedding, then relaxation of
/// zero-rest-length length springs and pressure springs that push every triangle outward in
/// proportion to its area. Ours: every vertex moves in z only (the seed moves all but the
/// silhouette's in x, y too), which keeps the drawing's projection exact and makes the order of each
/// stack a set of linear inequalities: enforce_stack_order keeps the sheets from passing through
/// each other (the fix the seed proposes in §3.7.1). Returns canvas pixels.
std::vector<double> inflate_mass_spring(const PlanarTriangulation& triangulation, const Paneling& paneling,
                                        const std::vector<double>& embedding,
                                        const MassSpringInflationOptions& options = {});

}  // namespace inkshape::core
