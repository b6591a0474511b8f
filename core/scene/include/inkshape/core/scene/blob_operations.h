#pragma once

#include <string_view>
#include <vector>

#include "inkshape/core/blobs/blob.h"
#include "inkshape/core/scene/hierarchy.h"
#include "inkshape/core/scene/session_state.h"
#include "inkshape/core/sketch/stroke.h"

namespace inkshape::core {

/// Blobs-mode operations (seed chapter 4). `part = kNoPart` means "the selected part".
namespace op {
struct StrokeOp {
  static constexpr std::string_view name = "stroke";
  Stroke stroke;  // a closed stroke, inflated into a blob (§4.3.1) and attached (§4.3.2)
};
struct Symmetrize {
  static constexpr std::string_view name = "symmetrize";
  PartId part = kNoPart;  // the parent whose children are mirrored
};
struct Merge {
  static constexpr std::string_view name = "merge";
  std::vector<PartId> parts;
};
struct MergeGuided {
  static constexpr std::string_view name = "merge_guided";
  PartId first = kNoPart, second = kNoPart;
  Stroke guide;
};
struct Oversketch {
  static constexpr std::string_view name = "oversketch";
  PartId part = kNoPart;
  Stroke target;
};
}  // namespace op

/// What blobs-mode operations are modelled with.
struct BlobModelling {
  const BlobOptions& blobs;
  const HierarchyOptions& hierarchy;
  SilhouetteCache* silhouettes = nullptr;  // the session's, for the parent search; may be null
};

/// Inflates a closed stroke and attaches it to the part it overlaps most (seed §4.3.1-4.3.2);
/// the new blob is selected. Throws InvalidInput for a stroke that cannot be inflated,
/// NumericalFailure for a fit that fails.
void apply_operation(const op::StrokeOp& o, SessionState& s, const BlobModelling& m, OperationResult& r);
/// Mirrors a parent's children about its plane (seed §4.3.2). Throws InvalidOperation.
void apply_operation(const op::Symmetrize& o, SessionState& s, const BlobModelling& m, OperationResult& r);
/// Automatic merge (seed §4.3.3); the merged part is selected. Throws InvalidOperation,
/// NumericalFailure.
void apply_operation(const op::Merge& o, SessionState& s, const BlobModelling& m, OperationResult& r);
/// Merge along a guidance stroke (seed §4.3.3); the merged part is selected. Throws
/// InvalidOperation, NumericalFailure.
void apply_operation(const op::MergeGuided& o, SessionState& s, const BlobModelling& m, OperationResult& r);
/// Over-sketching (seed §4.3.4). Throws InvalidOperation, NumericalFailure.
void apply_operation(const op::Oversketch& o, SessionState& s, const BlobModelling& m, OperationResult& r);

}  // namespace inkshape::core
