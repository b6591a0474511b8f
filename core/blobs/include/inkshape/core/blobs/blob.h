#pragma once

#include "inkshape/core/blobs/inflation.h"
#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/implicit/implicit_remeshing.h"
#include "inkshape/core/implicit/polygonizer.h"
#include "inkshape/core/implicit/variational_implicit.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// How a blob's display mesh is made from its implicit (docs/implicit_surfaces.md §4).
struct BlobMeshOptions {
  bool remesh = true;
  /// World units per canvas pixel: the bounds below are in pixels, the one scale at which a mesh is
  /// seen (the session sets it from its canvas; the default is the default 1024 px canvas's).
  double pixel = kCanvasWorldWidth / 1024.0;
  double polygonize_cells_per_width = 3.0;  // the coarse polygonization the remesher starts from
  double polygonize_max_cell = 0.4;         // world units
  std::size_t max_triangles = 400'000;      // the remesher stops splitting there (a fit gone wrong)
  double chord_error_px = 0.6;              // the curvature sizing's chord error
  double min_edge_px = 0.75;                // the shortest edges, at the tightest curvature
  double max_edge_widths = 0.25;            // the longest edges, on flat parts, as a fraction of the width
  double max_offset_px = 0.2;               // the outward chord compensation's bound
  int iterations = 1;
};

struct BlobOptions {
  InflationOptions inflation;
  /// Polygonizer cells across the blob's width. The seed uses cell = 0.5 * width (2 cells per
  /// width) so that thin blobs stay as well resolved as fat ones; we keep the scaling with width
  /// (small and thin blobs cannot vanish: their cells shrink with them) but use 8 cells per width,
  /// because at 2 the silhouette of a disc is off by several pixels (measured: IoU 0.93 on the
  /// circle sketch), which the smooth shading of 2005 hid but a silhouette test does not.
  double cells_per_width = 8.0;
  double min_cell = 0.004;  // world units (about 0.7 px): bounds the cost of tiny blobs
  double max_cell = 0.25;   // world units: bounds the error of huge ones
  /// The finest cell the halving for a missed part may reach is the constraints' extent over this:
  /// it bounds the cost of a blob far longer than it is thin (a stroke with one point thousands of
  /// pixels off took 27 s in polygonizations at min_cell; found by fuzzing). A blob within the
  /// canvas (6 world units wide, 8 with its depth) still reaches min_cell.
  double max_cells_per_extent = 2048.0;
  /// The display mesh (docs/implicit_surfaces.md §4): the polygonization, made coarse, is
  /// remeshed on the implicit into well-shaped triangles sized by curvature. Off: the
  /// polygonization at the cell above is the mesh (the seed's).
  BlobMeshOptions mesh;
};

/// An implicit surface with its polygonization.
struct Blob {
  VariationalImplicit surface;
  double width = 0.0;  // world units; sets the polygonizer cell
  Mesh mesh;
  Polygonization stats;  // mesh is moved out; counts remain
  double fit_ms = 0.0;   // constraints and thin-plate solve
  double polygonize_ms = 0.0;
  double remesh_ms = 0.0;
  bool remesh_capped = false;  // the remesher reached max_triangles
};

/// The remesher's settings for a blob of this width (edge bounds and errors in world units).
ImplicitRemeshOptions blob_remesh_options(double width, const BlobMeshOptions& options);

/// The polygonizer cell for a blob of this width.
double blob_cell_size(double width, const BlobOptions& options);

/// Polygonizes a surface at the cell its width asks for, seeded at every zero constraint so that
/// every component is found; where a part of the surface is thinner than a cell (a seed finds no
/// sign change) the cell is halved and the surface polygonized again, down to min_cell or the
/// constraints' extent over max_cells_per_extent, whichever is coarser (a part thinner than that
/// is left out; stats.missed_seeds counts its seeds). Then, with
/// options.mesh.remesh, the polygonization is remeshed on the implicit (remesh_on_implicit).
/// Throws NumericalFailure when the surface is unbounded (escapes far beyond its constraints).
Blob polygonize_blob(VariationalImplicit surface, double width, const BlobOptions& options);

/// Inflation of one closed stroke (seed §4.3.1): prepare, place constraints, fit, polygonize.
/// Throws InvalidInput for strokes that cannot be inflated and NumericalFailure for fits that fail.
Blob inflate_stroke(const Stroke& stroke, const View& view, const BlobOptions& options);

}  // namespace inkshape::core
