#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "inkshape/core/completion/figural_completion.h"
#include "inkshape/core/contour/control_points.h"
#include "inkshape/core/contour/embedding.h"
#include "inkshape/core/contour/energy_inflation.h"
#include "inkshape/core/contour/mass_spring_inflation.h"
#include "inkshape/core/contour/planar_triangulation.h"
#include "inkshape/core/contour/surface_remeshing.h"
#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core {

enum class ContourInflation { energy, mass_spring };

struct ContourSurfaceOptions {
  FiguralCompletionOptions completion;
  int alternative = 0;                  // which completion configuration, 0 the best (seed §3.8)
  std::vector<ControlPointMove> moves;  // hidden control points the user moved in it (§3.8)
  ContourInflation inflation = ContourInflation::energy;
  PlanarTriangulationOptions triangulation;
  EmbeddingOptions embedding;
  EnergyInflationOptions energy;
  MassSpringInflationOptions mass_spring;
  bool remesh = false;  // isotropic remeshing of the inflated surface, contours protected (seed §3.7.1)
  SurfaceRemeshingOptions remeshing;
};

/// Milliseconds spent in each stage of build_contour_surface.
struct ContourStageTimes {
  double completion = 0, triangulation = 0, panels = 0, paneling = 0, embedding = 0, inflation = 0, mesh = 0,
         remeshing = 0;
};

/// A contour drawing's surface and what was built on the way.
struct ContourSurface {
  Mesh mesh;  // world units (docs/coordinates.md), outward
  FiguralCompletion completion;
  int alternative = 0;
  std::size_t panels = 0, clusters = 0, surface_vertices = 0;
  std::size_t order_violations = 0;  // stack pairs out of order after inflation (0: no self-intersection)
  bool remeshed = false;             // false when not asked, or when the remeshed surface would intersect itself
  ContourStageTimes times;
};

/// SmoothSketch from strokes to surface (seed §3.4-3.7): figural completion, the chosen
/// configuration's labeled drawing triangulated (§3.5.2), its panels (§3.5.1), Williams' paneling
/// (§3.5.3), the topological embedding (§3.6), the inflation (§3.7) and the remeshing (§3.7.1). Throws
/// UncompletableDrawing with the completion's reason, InvalidInput for an alternative that does
/// not exist, a control point move that breaks a rule (named) or a degenerate drawing,
/// NumericalFailure when a solve fails or the surface it gives fails its checks (depths not finite
/// or running away, sheets out of order or crossing: docs/contour_surfaces.md §5): a failed surface
/// is an error, never a result.
ContourSurface build_contour_surface(const Sketch& sketch, const ContourSurfaceOptions& options = {});

/// The stages after completion, for one labeled drawing on a canvas (tests and benchmarks). Throws
/// as build_contour_surface; InvalidInput for a drawing whose vertices, edges and labels do not fit
/// together.
ContourSurface surface_from_labeled_drawing(const LabeledDrawing& drawing, const Canvas& canvas,
                                            const ContourSurfaceOptions& options = {});

}  // namespace inkshape::core
