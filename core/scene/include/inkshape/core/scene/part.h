#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "inkshape/core/contour/control_points.h"
#include "inkshape/core/curves/cross_section.h"
#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/implicit/variational_implicit.h"
#include "inkshape/core/sketch/camera.h"
#include "inkshape/core/sketch/stroke.h"

namespace inkshape::core {

using PartId = std::uint32_t;
inline constexpr PartId kNoPart = 0;  // ids start at 1 and are never reused

/// What a blob part carries beyond its mesh (seed §4.2): the implicit surface the mesh is a
/// polygonization of, and the width that sets its polygonizer cell. In the part frame.
struct BlobPayload {
  VariationalImplicit surface;
  double width = 0.0;  // world units
  friend bool operator==(const BlobPayload&, const BlobPayload&) = default;
};

/// Each modelling system's data of a part: the contour-surface (seed chapter 3) and curves
/// (chapter 5) systems add their own alternative here, with their own operations.
/// What a contour-surface part carries (seed chapter 3): the visible contours it was inferred from
/// and the completion chosen for them, enough to rebuild it or offer another alternative (§3.8).
struct ContourPayload {
  std::vector<Stroke> strokes;          // canvas pixels
  int alternative = 0;                  // the completion configuration, 0 the best
  std::vector<ControlPointMove> moves;  // hidden control points moved in it, in order (seed §3.8)
  /// Where the part frame sat in the sketching view's world when the surface was built (its centre
  /// of mass): a rebuilt surface, placed the same way, follows every move since.
  Eigen::Vector3d built_at = Eigen::Vector3d::Zero();
  friend bool operator==(const ContourPayload&, const ContourPayload&) = default;
};

/// What a multi-view curve part carries (seed chapter 5): its points, the view it was last drawn
/// or redrawn in (whose sight lines give the next redraw's epipolar lines, §5.1.2 step 4), the
/// pen's pressure along it and the cross-sections drawn on it, in the part frame.
struct CurvePayload {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> pressure;  // per point, in [0, 1]
  Camera drawn_in;               // world
  std::vector<SectionKey> sections;
  friend bool operator==(const CurvePayload&, const CurvePayload&) = default;
};

using PartPayload = std::variant<BlobPayload, ContourPayload, CurvePayload>;

/// A part's geometry: its display mesh and its system's payload, in the part frame. Immutable
/// once made and shared between the scene's undo states: an edit makes a new shape, so an undo
/// state costs only what changed (docs/architecture.md, "Undo").
struct PartShape {
  Mesh mesh;
  PartPayload payload;

  friend bool operator==(const PartShape& a, const PartShape& b) {
    return a.mesh.positions == b.mesh.positions && a.mesh.normals == b.mesh.normals &&
           a.mesh.triangles == b.mesh.triangles && a.payload == b.payload;
  }
};

/// Makes a shared shape of a mesh and a payload.
inline std::shared_ptr<const PartShape> make_shape(Mesh mesh, PartPayload payload) {
  return std::make_shared<const PartShape>(PartShape{std::move(mesh), std::move(payload)});
}

/// Whether `kept` was taken from `shape` itself. Shapes never change, so this says whether a part's
/// mesh changed without reading it. Compared by owner: a new shape allocated where a freed one
/// was is not taken for it, since `kept` holds the old one's control block.
inline bool same_shape(const std::weak_ptr<const PartShape>& kept, const std::shared_ptr<const PartShape>& shape) {
  return !kept.owner_before(shape) && !shape.owner_before(kept);
}

/// One node of the modelling hierarchy (seed §4.3.2, Figure 4.9): a shape with its transform
/// relative to its parent, its children, and what it came from. Cheap to copy: the shape is shared.
struct Part {
  PartId id = kNoPart;
  std::string name;
  PartId parent = kNoPart;
  std::vector<PartId> children;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // part frame -> parent frame (world for roots)
  std::shared_ptr<const PartShape> shape;                   // never null for a part in a scene
  /// Normal of the plane (through the part's origin, in its frame) the part is symmetric about:
  /// an inflated blob is symmetric about the plane it was drawn on (seed §4.3.2, symmetrize).
  Eigen::Vector3d symmetry_normal = Eigen::Vector3d::UnitZ();
  std::string origin;  // what made it: inflate, merge, merge_guided, symmetrize, oversketch

  /// The display mesh, in the part frame.
  const Mesh& mesh() const { return shape->mesh; }
  /// The blob payload, or null for a part of another system.
  const BlobPayload* blob() const { return std::get_if<BlobPayload>(&shape->payload); }
  /// The contour-surface payload, or null for a part of another system.
  const ContourPayload* contour() const { return std::get_if<ContourPayload>(&shape->payload); }
  /// The curve payload, or null for a part of another system.
  const CurvePayload* curve() const { return std::get_if<CurvePayload>(&shape->payload); }

  friend bool operator==(const Part& a, const Part& b) {
    const bool same_shape = a.shape == b.shape || (a.shape && b.shape && *a.shape == *b.shape);
    return a.id == b.id && a.name == b.name && a.parent == b.parent && a.children == b.children &&
           a.local.matrix() == b.local.matrix() && same_shape && a.symmetry_normal == b.symmetry_normal &&
           a.origin == b.origin;
  }
};

}  // namespace inkshape::core
