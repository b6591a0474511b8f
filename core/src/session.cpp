#include "inkshape/core/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "inkshape/core/errors.h"
#include "inkshape/core/merge.h"
#include "inkshape/core/oversketch.h"
#include "inkshape/core/symmetrize.h"

namespace inkshape::core {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

std::string operation_name(const Operation& op) {
  return std::visit(Overloaded{
                        [](const op::StrokeOp&) { return std::string("stroke"); },
                        [](const op::ViewOp&) { return std::string("view"); },
                        [](const op::Select&) { return std::string("select"); },
                        [](const op::Translate&) { return std::string("translate"); },
                        [](const op::Rotate&) { return std::string("rotate"); },
                        [](const op::Symmetrize&) { return std::string("symmetrize"); },
                        [](const op::Merge&) { return std::string("merge"); },
                        [](const op::MergeGuided&) { return std::string("merge_guided"); },
                        [](const op::Oversketch&) { return std::string("oversketch"); },
                        [](const op::Delete&) { return std::string("delete"); },
                        [](const op::Undo&) { return std::string("undo"); },
                        [](const op::Redo&) { return std::string("redo"); },
                    },
                    op);
}

Session::Session(SessionOptions options) : options_(std::move(options)) { state_.view.canvas = options_.canvas; }

PartId Session::resolve(PartId part, const State& s) const {
  const PartId id = part == kNoPart ? s.selected : part;
  if (id == kNoPart) throw InvalidOperation("no part is selected");
  if (!s.scene.contains(id)) throw InvalidOperation("no part " + std::to_string(id));
  return id;
}

OperationResult Session::run(const Operation& operation, State& s) {
  OperationResult r;
  r.operation = operation_name(operation);
  std::visit(Overloaded{
                 [&](const op::StrokeOp& o) {
                   // seed §4.3.1 then §4.3.2: inflate, then attach to the part it overlaps most.
                   Blob blob = inflate_stroke(o.stroke, s.view, options_.blobs);
                   const auto t0 = std::chrono::steady_clock::now();
                   r.parent = choose_parent(s.scene, blob.mesh, s.view, options_.hierarchy);
                   r.stages = {{"fit_ms", blob.fit_ms},
                               {"polygonize_ms", blob.polygonize_ms},
                               {"hierarchy_ms", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()}};
                   const PartId id = add_blob(s.scene, std::move(blob), s.view, "blob" + std::to_string(s.scene.size() + 1));
                   if (r.parent.parent != kNoPart) s.scene.reparent(id, r.parent.parent);
                   r.created.push_back(id);
                   s.selected = id;
                 },
                 [&](const op::ViewOp& o) {
                   const Eigen::Matrix3d& m = o.rotation;
                   if (!m.allFinite() || (m * m.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || m.determinant() < 0)
                     throw InvalidInput("view rotation is not a rotation matrix");
                   s.view.rotation = m;
                 },
                 [&](const op::Select& o) { s.selected = o.part == kNoPart ? kNoPart : resolve(o.part, s); },
                 [&](const op::Translate& o) {
                   const PartId id = resolve(o.part, s);
                   if (!std::isfinite(o.dx) || !std::isfinite(o.dy)) throw InvalidInput("translation is not finite");
                   if (o.ground) {
                     const double ground_y = s.scene.world_mesh(id).bounds().first.y();
                     translate_part(s.scene, id, ground_drag(s.view, o.from, o.from + Eigen::Vector2d(o.dx, o.dy), ground_y));
                   } else {
                     translate_part(s.scene, id, view_plane_drag(s.view, o.dx, o.dy));
                   }
                 },
                 [&](const op::Rotate& o) {
                   rotate_part(s.scene, resolve(o.part, s), o.axis, o.angle_deg * M_PI / 180.0, o.pivot);
                 },
                 [&](const op::Symmetrize& o) { r.created = symmetrize(s.scene, resolve(o.part, s)); },
                 [&](const op::Merge& o) {
                   std::vector<PartId> parts;
                   for (PartId p : o.parts) parts.push_back(resolve(p, s));
                   const MergeReport m = merge_parts(s.scene, parts, options_.blobs, {}, s.view, options_.hierarchy);
                   r.created.push_back(m.merged);
                   r.removed = parts;
                   s.selected = m.merged;
                 },
                 [&](const op::MergeGuided& o) {
                   const PartId a = resolve(o.first, s), b = resolve(o.second, s);
                   const MergeReport m = merge_parts_guided(s.scene, a, b, o.guide, s.view, options_.blobs, {}, options_.hierarchy);
                   r.created.push_back(m.merged);
                   r.removed = {a, b};
                   s.selected = m.merged;
                 },
                 [&](const op::Oversketch& o) {
                   oversketch_part(s.scene, resolve(o.part, s), o.target, s.view, options_.blobs, {});
                 },
                 [&](const op::Delete& o) {
                   const PartId id = resolve(o.part, s);
                   s.scene.remove(id);
                   r.removed.push_back(id);
                   if (s.selected == id) s.selected = kNoPart;
                 },
                 [&](const op::Undo&) {},
                 [&](const op::Redo&) {},
             },
             operation);
  return r;
}

OperationResult Session::apply(const Operation& operation) {
  const auto start = std::chrono::steady_clock::now();
  OperationResult r;
  if (std::holds_alternative<op::Undo>(operation)) {
    if (undo_.empty()) throw InvalidOperation("nothing to undo");
    redo_.push_back(std::move(state_));
    state_ = std::move(undo_.back());
    undo_.pop_back();
    r.operation = "undo";
  } else if (std::holds_alternative<op::Redo>(operation)) {
    if (redo_.empty()) throw InvalidOperation("nothing to redo");
    undo_.push_back(std::move(state_));
    state_ = std::move(redo_.back());
    redo_.pop_back();
    r.operation = "redo";
  } else {
    // Work on a copy: a throw leaves the session as it was.
    State next = state_;
    r = run(operation, next);
    undo_.push_back(std::move(state_));
    if (undo_.size() > options_.max_undo) undo_.erase(undo_.begin());
    redo_.clear();
    state_ = std::move(next);
  }
  log_.push_back(operation);
  r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace inkshape::core
