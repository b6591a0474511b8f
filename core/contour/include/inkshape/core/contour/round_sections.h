#pragma once

#include <vector>

#include <Eigen/Core>

#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/planar_triangulation.h"

namespace inkshape::core {

struct RoundSectionOptions {
  int smoothing_passes = 12;  // averages of the ratio over neighbours, weighted by area and f
};

/// Per surface vertex, the factor c that makes c f (f: inflation_fields' -Lap f = 4 solution) the
/// squared height of a shape with round cross-sections (ours, docs/contour_surfaces.md §5, after
/// the seed's §6.2.2 call for a prior on free-form shapes). A round body over an ellipse with axes
/// A >= B has z^2 = B^2 (1 - x^2/A^2 - y^2/B^2), whose Laplacian is -2 (1 + B^2/A^2); f has the
/// same level sets, and B^2/A^2 is the ratio of its Hessian's eigenvalues. So c = (1 + ratio) / 2:
/// 1 on a disc (a sphere, as before), 1/2 on a strip (a round tube, where sqrt(f) was sqrt(2) too
/// thick). The ratio is smoothed with weights area * f, so that the noisy Hessians beside the folds
/// take their values from the interior.
std::vector<double> round_section_factors(const PlanarTriangulation& triangulation, const Paneling& paneling,
                                          const std::vector<double>& f, const RoundSectionOptions& options = {});

/// Per surface vertex, the point of the drawing its round cross-section is centred on (ours,
/// docs/contour_surfaces.md §5): q + c grad f / (2 inflation), with f solving -Lap f = 4 inflation
/// and c its round_section_factors. Over a strip of half-width r, f = 2 inflation (r^2 - y^2) and
/// c = 1/2: the point on the strip's middle line; over a disc (c = 1), its centre. A tube whose
/// middle line dives in depth has its whole cross-section at the middle line's depth, rims included.
std::vector<Eigen::Vector2d> section_centres(const PlanarTriangulation& triangulation, const Paneling& paneling,
                                             const std::vector<double>& f, const std::vector<double>& c,
                                             double inflation);

}  // namespace inkshape::core
