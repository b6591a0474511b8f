#pragma once

#include <cstddef>
#include <vector>

#include "inkshape/core/contour/paneling.h"

namespace inkshape::core {

struct StackOrderOptions {
  double min_gap = 1.0;    // z(front) - z(back) at least this (depth units of the target)
  double stiffness = 1e3;  // weight of an active constraint against the smoothness of the change
  double anchor = 1e-2;    // pull of every vertex towards its target
  int max_rounds = 40;
};

/// The depths closest to `target` (the change as smooth as possible: sum over edges of the change's
/// differences squared, plus a small anchor) that keep every stack ordered, z(front) - z(back) >=
/// min_gap for every pair of Paneling::order (ours, beyond the seed, §3.7.1: its inflation lets
/// sheets pass through each other). An active set as in Monster Mash's layering: violated pairs
/// become equalities at the gap and the system is solved again, until none is violated.
std::vector<double> enforce_stack_order(const Paneling& paneling, const std::vector<double>& target,
                                        const StackOrderOptions& options = {});

/// The pairs of Paneling::order that are not strictly in front (z(front) <= z(back)): 0 means the
/// surface, whose sheets all lie over one triangulation and interpolate linearly, has no
/// self-intersection (docs/contour_surfaces.md §5).
std::size_t stack_order_violations(const Paneling& paneling, const std::vector<double>& z);

}  // namespace inkshape::core
