#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/implicit/variational_implicit.h"

namespace inkshape::core {

struct CentreSelectionOptions {
  /// Accepted surface error, world units: a constraint is satisfied when |f - value| / |grad f|
  /// is below this (about 0.34 canvas px at the default 1024 px canvas).
  double tolerance = 0.002;
  std::size_t initial_centres = 160;
  std::size_t batch = 120;         // worst constraints added per round
  std::size_t max_centres = 1400;  // the fit stops growing here (dense solve: 8 m^2 bytes)
};

struct CentreSelection {
  VariationalImplicit surface;
  std::size_t candidates = 0;
  std::size_t rounds = 0;
  double max_error = 0.0;  // world units, over all candidates, at the end
};

/// Greedy centre selection in the manner of Carr et al. (seed [19], docs/implicit_surfaces.md §2): fit a
/// spread-out subset of the constraints, measure the error at every constraint, add the worst
/// ones above the tolerance and refit, until every constraint is within tolerance or the fit
/// reaches max_centres. Zero/plus pairs are added together (the plus point is what orients the
/// surface). `pairs[i]` is the index of constraint i's partner, or -1.
CentreSelection select_centres(const std::vector<Constraint>& candidates, const std::vector<int>& pairs,
                               const CentreSelectionOptions& options = {});

/// Zero and plus constraints sampled from a mesh's vertices about `spacing` apart (a grid-hashed
/// Poisson-disk pick), the plus point `plus_offset` out along the vertex normal (seed §4.2, after
/// Turk and O'Brien). `keep` filters vertices (true = keep). Appends to `out` and `pairs`.
void sample_surface_constraints(const Mesh& mesh, double spacing, double plus_offset,
                                const std::function<bool(const Eigen::Vector3d&)>& keep, std::vector<Constraint>& out,
                                std::vector<int>& pairs);

}  // namespace inkshape::core
