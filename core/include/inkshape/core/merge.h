#pragma once

#include <vector>

#include "inkshape/core/blob.h"
#include "inkshape/core/centre_selection.h"
#include "inkshape/core/hierarchy.h"
#include "inkshape/core/scene.h"
#include "inkshape/core/stroke.h"
#include "inkshape/core/view.h"

namespace inkshape::core {

struct MergeOptions {
  double plus_offset = 0.05;       // plus points along the sampled normals (seed §4.3.1's 0.05)
  double sample_spacing = 2.0;     // surface samples this many polygonizer cells apart
  CentreSelectionOptions selection;
  double sigma = 0.8;              // guided merge: region of influence (seed §4.3.3)
  double delta = 0.0;              // guided merge: the seed's delta_1, delta_2
  double snap_px = 40.0;           // guidance stroke ends must start this close to a silhouette
  /// The merged blob is polygonized at the largest part's cell, but fine enough that the smallest
  /// keeps this many cells across its width (the seed's "details of the small one may disappear",
  /// §4.5, without paying the small part's cell over the whole merged surface).
  double min_cells_small = 3.0;
};

/// The width whose polygonizer cell a merge of parts of these widths uses (see min_cells_small).
double merged_width(const std::vector<double>& widths, const BlobOptions& blobs, const MergeOptions& options);

/// What a merge did, for the report.
struct MergeReport {
  PartId merged = kNoPart;
  std::size_t candidates = 0;  // sampled constraints before centre selection
  std::size_t centres = 0;     // in the fitted surface
  double max_error = 0.0;      // accepted surface error, world units
};

/// Automatic merge of two or more parts (seed §4.3.3 after Barthe et al.): each surface is
/// sampled into zero and plus points; those of a blob that lie inside any other (f_other < 0)
/// are dropped; the rest are fitted (greedy centre selection) and polygonized. The merged part
/// takes the first part's place in the hierarchy and adopts every merged part's children.
/// Throws InvalidOperation for fewer than two distinct parts, or a part merged with itself.
MergeReport merge_parts(Scene& scene, const std::vector<PartId>& parts, const BlobOptions& blobs,
                        const MergeOptions& options, const View& view, const HierarchyOptions& hierarchy);

/// Merge along a guidance stroke (seed §4.3.3): the stroke's ends are snapped to the nearest
/// silhouette points S (on the first part) and E (on the second), the stroke is projected onto
/// the plane through S and E parallel to their mean normal, constraints inside the other blob
/// or in the extrusion-space triangle (0, s, 0), (0, 0, sigma), (0, 0, 0) are dropped, and the
/// projected stroke adds zero points with plus points along its in-plane normal.
/// Our addition, so that it works for parts that do not touch: the seed constrains only the one
/// drawn profile, which cannot close a bridge (measured: the fit stays positive under the
/// profile, two components; adding the profile revolved around the axis as constraints gave
/// hollow necks of genus 5-9). So the surface that is sampled is the union of the two blobs and a
/// neck — the profile revolved about the axis through the parts' centres — with a band around
/// each crease left unconstrained for the refit to fill with a fillet. Throws InvalidOperation when a stroke end is far from both silhouettes.
MergeReport merge_parts_guided(Scene& scene, PartId first, PartId second, const Stroke& guide, const View& view,
                               const BlobOptions& blobs, const MergeOptions& options, const HierarchyOptions& hierarchy);

/// Points of a world mesh's contour generator in a view (where the normal turns from facing the
/// eye to facing away), with their normals.
struct SilhouettePoint {
  Eigen::Vector3d position;
  Eigen::Vector3d normal;
};
std::vector<SilhouettePoint> contour_generator(const Mesh& world_mesh, const View& view);

}  // namespace inkshape::core
