#pragma once

#include <vector>

#include "inkshape/core/completion/labeled_drawing.h"
#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/planar_triangulation.h"

namespace inkshape::core {

struct EmbeddingOptions {
  double order_force = 10.0;  // C of the ordering springs C e^(1 - d), d < 1 (seed §3.6; the seed gives no value)
  double inter_stack = 1.3;   // zero-rest-length springs between clusters joined by an edge copy (seed §3.6)
  double loop_spring = 0.5;   // springs from a loop's own vertex to the tees and cusps (seed §3.6.1)
  int max_newton_steps = 100;
};

/// The topological embedding's depths (seed §3.6), one per surface vertex, in the seed's units
/// (the drawing spans [-1, 1]; stacks are one unit apart at rest). Cluster vertices (over the
/// drawing's vertices and over every edge's middle, the mid-edge vertices of Figure 3.28) are
/// placed by the mass-spring system, solved as the minimum of its convex energy by Newton's
/// method; edges interpolate linearly by arc length; panel interiors are harmonic in their
/// boundary depths with mean-value weights, positive, so that every interior depth is a strict
/// average and the sheets of a stack keep their order (the seed's proof in §3.6). Throws
/// NumericalFailure when Newton's method does not converge in max_newton_steps or a solve is singular.
std::vector<double> embed_paneling(const LabeledDrawing& drawing, const PlanarTriangulation& triangulation,
                                   const Paneling& paneling, const EmbeddingOptions& options = {});

}  // namespace inkshape::core
