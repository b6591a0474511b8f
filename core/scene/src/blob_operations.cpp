#include "inkshape/core/scene/blob_operations.h"

#include <chrono>

#include "inkshape/core/scene/blob_parts.h"
#include "inkshape/core/scene/symmetrize.h"

namespace inkshape::core {

// seed §4.3.1 then §4.3.2: inflate, then attach to the part it overlaps most.
void apply_operation(const op::StrokeOp& o, SessionState& s, const BlobModelling& m, OperationResult& r) {
  Blob blob = inflate_stroke(o.stroke, s.view, m.blobs);
  const auto t0 = std::chrono::steady_clock::now();
  r.parent = choose_parent(s.scene, blob.mesh, s.view, m.hierarchy, m.silhouettes);
  r.stages = {
      {"fit_ms", blob.fit_ms},
      {"polygonize_ms", blob.polygonize_ms},
      {"hierarchy_ms", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()}};
  const PartId id = add_blob(s.scene, std::move(blob), s.view, "blob" + std::to_string(s.scene.size() + 1));
  if (r.parent.parent != kNoPart) s.scene.reparent(id, r.parent.parent);
  r.created.push_back(id);
  s.selected = id;
}

void apply_operation(const op::Symmetrize& o, SessionState& s, const BlobModelling&, OperationResult& r) {
  r.created = symmetrize(s.scene, resolve_part(o.part, s));
}

void apply_operation(const op::Merge& o, SessionState& s, const BlobModelling& m, OperationResult& r) {
  std::vector<PartId> parts;
  for (PartId p : o.parts) parts.push_back(resolve_part(p, s));
  const MergeReport merged = merge_parts(s.scene, parts, m.blobs, {}, s.view, m.hierarchy);
  r.created.push_back(merged.merged);
  r.removed = parts;
  s.selected = merged.merged;
}

void apply_operation(const op::MergeGuided& o, SessionState& s, const BlobModelling& m, OperationResult& r) {
  const PartId a = resolve_part(o.first, s), b = resolve_part(o.second, s);
  const MergeReport merged = merge_parts_guided(s.scene, a, b, o.guide, s.view, m.blobs, {}, m.hierarchy);
  r.created.push_back(merged.merged);
  r.removed = {a, b};
  s.selected = merged.merged;
}

void apply_operation(const op::Oversketch& o, SessionState& s, const BlobModelling& m, OperationResult&) {
  oversketch_part(s.scene, resolve_part(o.part, s), o.target, s.view, m.blobs, {});
}

}  // namespace inkshape::core
