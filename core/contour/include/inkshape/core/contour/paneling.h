#pragma once

#include <array>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/completion/labeled_drawing.h"
#include "inkshape/core/contour/panels.h"
#include "inkshape/core/contour/planar_triangulation.h"

namespace inkshape::core {

/// Williams' abstract surface over the drawing (seed §3.5.3): one copy of every panel's triangles
/// per sheet, glued along the contours. Its vertices are the clusters of the stacks over the
/// triangulation's points.
struct Paneling {
  std::vector<int> point;                     // per surface vertex, its triangulation point
  std::vector<std::array<int, 3>> triangles;  // outward: even sheets counter-clockwise from +z, odd ones reversed
  std::vector<int> triangle_sheet;            // sheet index in its panel's stack, 0 nearest the viewer
  std::vector<int> triangle_panel;
  std::vector<int> triangle_source;  // the triangulation's triangle it is a copy of
  /// Per triangle corner: +1 when it lies on the fold of a contour whose front sheet it is, -1 when it is
  /// the back sheet, 0 elsewhere (the side a fold vertex is approached from; energy_inflation.h).
  std::vector<std::array<signed char, 3>> corner_side;
  /// Consecutive distinct vertices of every stack, (front, back): the embedding keeps
  /// z(front) > z(back) (docs/contour_labels.md §1.4).
  std::vector<std::pair<int, int>> order;
  std::vector<std::pair<int, int>> folds;  // surface edges on the contour generator
  std::vector<bool> on_fold;
  std::vector<bool> on_contour;  // over a drawn or hidden contour
  /// Per drawing edge, its copies in the surface (seed §3.6 "embedding edges"): each a chain of
  /// vertices along the edge's triangulation points, one per sheet of the left panel, the fold
  /// counted once.
  std::vector<std::vector<std::vector<int>>> edge_copies;
  /// Per drawing vertex, its clusters (the surface vertices over it).
  std::vector<std::vector<int>> vertex_clusters;
  std::size_t vertex_count() const { return point.size(); }
};

/// The paneling construction (seed §3.5.3, docs/contour_labels.md §1.3-1.5). Around every
/// triangulation point the triangles fall into sectors between contour edges; each (sector, sheet)
/// is a corner, and every contour edge with label k glues the corners on its two sides: sheets
/// i < k of its left panel to sheets i of its right, k to k + 1 of the left (the fold), i >= k + 2 to
/// i - 2. The union-find classes are the surface vertices; a point where two distinct drawing points
/// meet (the pinch of the bean, Figure 3.25) has a sector for each and stays two vertices. Throws
/// InvalidInput when a contour's sheets disagree with its label.
Paneling build_paneling(const LabeledDrawing& drawing, const PlanarTriangulation& triangulation, const Panels& panels);

}  // namespace inkshape::core
