#pragma once

#include <vector>

#include "inkshape/core/contour/paneling.h"
#include "inkshape/core/contour/planar_triangulation.h"

namespace inkshape::core {

struct EnergyInflationOptions {
  double inflation = 1.0;   // 1: a disc becomes a sphere (Monster Mash's c = 4)
  double layer_step = 1.0;  // the embedding's unit step, as a fraction of the thickest point's height
  double folded_layer_step = 3.0;  // its factor on a component that passes behind itself (a bean, a tilted torus)
  double offset_smoothing = 4.0;   // the reach of the heat flow that smooths the layers' offset, in spacings (0: none)
  bool tilt_rings = true;          // a ring lies in its most compact plane (component_tilt.h)
  double min_gap = 0.02;    // the least distance between sheets of a stack, same fraction
  bool round_sections = true;  // heights of round cross-sections (round_sections.h), else sqrt(f) as Monster Mash
};

/// Poisson inflation of the embedded paneling (ours, after Monster Mash, docs/contour_surfaces.md
/// §5; the seed's §3.7.2 minimizes curvature with Surface Evolver instead). The surface cut along
/// its folds falls into patches; on each, f solves -Lap f = 4 * inflation with f = 0 on the folds (the
/// finite-element Laplacian of the drawing's metric; f < 0 is taken as 0), and sqrt(f) rises vertically from
/// every fold as a contour generator must. Its sign s is harmonic with s = +1 at folds the patch
/// is the front sheet of and -1 at those it is the back sheet of, so a sheet between a fold it
/// fronts and one it backs (the bean's hidden lobe) turns smoothly. Depth = offset + s sqrt(c f):
/// c from round_section_factors, the offset from layer_offset (layer_step * height * embedding,
/// times folded_layer_step on a component that passes behind itself, plus a ring's plane
/// (ring_tilts) at its sections' centres (section_centres), smoothed by heat flow); then
/// enforce_stack_order keeps every stack apart. Returns canvas pixels.
std::vector<double> inflate_energy(const PlanarTriangulation& triangulation, const Paneling& paneling,
                                   const std::vector<double>& embedding, const EnergyInflationOptions& options = {});

/// -Lap f = 4 * inflation on the paneling with f = 0 at fold vertices (inflate_energy's squared
/// heights before round_section_factors), and the fold-side sign field s; exposed for tests.
struct InflationFields {
  std::vector<double> f, s;
};
InflationFields inflation_fields(const PlanarTriangulation& triangulation, const Paneling& paneling, double inflation);

}  // namespace inkshape::core
