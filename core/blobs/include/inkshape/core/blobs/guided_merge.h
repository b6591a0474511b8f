#pragma once

#include <Eigen/Core>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/blobs/merge.h"
#include "inkshape/core/sketch/stroke.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// Two blobs in world coordinates and the points the neck's axis joins (their parts' frame
/// origins, at the centres of mass they were made with).
struct GuidedMergeInput {
  Blob first, second;
  Eigen::Vector3d first_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d second_centre = Eigen::Vector3d::Zero();
};

/// Merge along a guidance stroke (seed §4.3.3): the stroke's ends are snapped to the nearest
/// silhouette points S (on the first blob) and E (on the second), the stroke is projected onto
/// the plane through S and E parallel to their mean normal, constraints inside the other blob
/// or in the extrusion-space triangle (0, s, 0), (0, 0, sigma), (0, 0, 0) are dropped, and the
/// projected stroke adds zero points with plus points along its in-plane normal.
/// Our addition, so that it works for blobs that do not touch: the seed constrains only the one
/// drawn profile, which cannot close a bridge (measured: the fit stays positive under the
/// profile, two components; adding the profile revolved around the axis as constraints gave
/// hollow necks of genus 5-9). So the surface that is sampled is the union of the two blobs and a
/// neck — the profile revolved about the axis through the centres — with a band around each
/// crease left unconstrained for the refit to fill with a fillet. Throws InvalidOperation when a
/// stroke end is far from both silhouettes, the centres coincide or the stroke does not run
/// between the blobs; NumericalFailure when the fit fails.
MergedBlob merge_blobs_guided(const GuidedMergeInput& input, const Stroke& guide, const View& view,
                              const BlobOptions& options, const MergeOptions& merge);

}  // namespace inkshape::core
