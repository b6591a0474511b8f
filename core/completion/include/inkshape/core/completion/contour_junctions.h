#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core {

struct JunctionOptions {
  double resample_px = 15.0;   // Igarashi's resampling (seed §3.4.1)
  double tee_px = 12.0;        // an endpoint this close to a stroke's interior is a tee (§3.4.2)
  double regular_px = 20.0;    // endpoints this close can be one contour drawn in pieces (Figure 3.10)
  double regular_angle = 0.6;  // ... when both ends turn by less than this (radians) to meet
  double same_point_px = 3.0;  // ends this close are glued whatever the angle (a closed stroke)
};

/// One piece of visible contour after gluing: a polyline in canvas pixels, in the direction drawn
/// (the surface on its left as the user sees it, docs/coordinates.md); closed when its ends met.
struct ContourChain {
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
  std::vector<int> strokes;  // the input strokes it was glued from, in order
};

enum class EndpointKind { tee, cusp };

/// A visible-contour endpoint that needs a hidden continuation (seed §3.4.2-3.4.3).
struct ContourEndpoint {
  EndpointKind kind = EndpointKind::cusp;
  int chain = 0;
  bool at_start = false;                               // the chain's first point (else its last)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // snapped onto the touched contour for tees
  /// The direction a hidden completion leaves in (Figure 3.11): along the contour's tangent for a
  /// tee, opposite to it for a cusp; unit length.
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  int touched_chain = -1;           // tees: the contour it ends on
  std::size_t touched_segment = 0;  // ... and the segment there
};

struct ContourJunctions {
  std::vector<ContourChain> chains;
  std::vector<ContourEndpoint> endpoints;
  std::size_t tees() const;
  std::size_t cusps() const;
};

/// Preprocessing and junctions (seed §3.4.1-3.4.2): resamples the strokes, glues "regular"
/// endpoint pairs (close, nearly collinear ends: a contour drawn in several strokes, or a closed
/// stroke's two ends), then classifies the remaining endpoints: a tee when it lies within tee_px of
/// a contour's interior (its own stroke's too, away from the endpoint itself), snapped onto it;
/// otherwise a visible cusp. Throws InvalidInput for a stroke with fewer than 2 distinct points.
ContourJunctions find_junctions(const Sketch& sketch, const JunctionOptions& options = {});

}  // namespace inkshape::core
