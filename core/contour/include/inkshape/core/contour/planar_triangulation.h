#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/completion/labeled_drawing.h"

namespace inkshape::core {

struct PlanarTriangulationOptions {
  double spacing_px = 0;      // contour sampling and triangle size; 0: 1/60 of the drawing's diagonal, in [3, 12] px,
                              // coarser where max_triangles needs it
  std::size_t max_triangles = 200000;  // the triangles the default spacing allows over the drawing's bounds
  double min_angle_deg = 20;  // the mesher's quality bound (Ruppert/Shewchuk; CGAL guarantees up to 20.7)
  /// Rows of points beside every contour, at these fractions of the spacing (see add_fold_rows).
  std::vector<double> fold_rows = {1.0 / 64, 1.0 / 16, 1.0 / 4, 1.0 / 2, 1.0};
  /// The refinement's points closer than this to a row point are removed (a fraction of the spacing).
  double row_clearance = 0.5;
};

/// The labeled drawing as one constrained Delaunay triangulation (seed §3.5.2). Points are in
/// "plane" coordinates: canvas pixels with y flipped to point up, so that the user's
/// counter-clockwise is the numeric one and a triangle's corners run counter-clockwise.
struct PlanarTriangulation {
  std::vector<Eigen::Vector2d> points;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise, every finite face
  /// Per drawing edge, its points in order from `from` to `to`, Steiner points included: every
  /// consecutive pair is a constrained edge of the triangulation. At least 3 points.
  std::vector<std::vector<int>> edge_chains;
  std::vector<int> vertex_points;  // per drawing vertex, its point
  double spacing_px = 0;
};

/// Triangulates the plane under the labeled drawing: every edge resampled at the spacing and
/// inserted as a constraint, Delaunay refinement with the angle and size bounds inside the drawing,
/// then every chord (an unconstrained edge with both ends on contours) split at its midpoint, so
/// that no two sheets glued along a contour can share an edge that is not a contour edge (the role
/// of the seed's mid-edge vertices, §3.5.3; docs/contour_surfaces.md §1). One 2D point serves every sheet above it;
/// distinct drawing points at one location (Figure 3.25) stay distinct as different sectors around it (see paneling.h).
/// Throws InvalidInput for a drawing with a point that is not finite, an edge naming a vertex that
/// does not exist, or two contours that cross away from the drawing's vertices.
PlanarTriangulation triangulate_drawing(const LabeledDrawing& drawing, const PlanarTriangulationOptions& options = {});

/// The drawing in plane coordinates (y up), as triangulate_drawing sees it.
Eigen::Vector2d to_plane(const Eigen::Vector2d& canvas_px);

}  // namespace inkshape::core
