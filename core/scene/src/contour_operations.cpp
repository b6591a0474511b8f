#include "inkshape/core/scene/contour_operations.h"

#include <memory>
#include <string>

#include "inkshape/core/scene/contour_parts.h"
#include "inkshape/core/sketch/counted.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

Sketch drawing(const std::vector<Stroke>& strokes, const Canvas& canvas) { return {canvas, Mode::contour, strokes}; }

std::string summary(const FiguralCompletion& f) {
  return counted(f.junctions.tees(), "tee") + ", " + counted(f.junctions.cusps(), "cusp") + "; " +
         counted(f.configurations.size(), "configuration");
}

ContourSurface build(const std::vector<Stroke>& strokes, int alternative, const ContourModelling& m, OperationResult& r,
                     const std::vector<ControlPointMove>& moves = {}) {
  ContourSurfaceOptions o = m.contour;
  o.alternative = alternative;
  o.moves = moves;
  ContourSurface surface = build_contour_surface(drawing(strokes, m.canvas), o);
  const ContourStageTimes& t = surface.times;
  r.stages = {{"completion", t.completion}, {"triangulation", t.triangulation}, {"paneling", t.panels + t.paneling},
              {"embedding", t.embedding},   {"inflation", t.inflation},         {"remeshing", t.remeshing}};
  r.message = summary(surface.completion) + "; alternative " + std::to_string(alternative + 1) + " of " +
              std::to_string(surface.completion.configurations.size());
  return surface;
}

/// The contour part `id` rebuilt in place from its drawing with `alternative` and `moves`.
void rebuild(SessionState& s, PartId id, int alternative, std::vector<ControlPointMove> moves,
             const ContourModelling& m, OperationResult& r) {
  const ContourPayload* payload = s.scene.part(id).contour();
  if (!payload) throw InvalidOperation("part " + std::to_string(id) + " is not a contour surface");
  const ContourPayload rebuilt{payload->strokes, alternative, std::move(moves), payload->built_at};
  const ContourSurface surface = build(rebuilt.strokes, alternative, m, r, rebuilt.moves);
  // In place: the new surface in the part's frame as the first one was placed in it, so the part
  // keeps every move and turn made since.
  const Eigen::Isometry3d to_local(Eigen::Translation3d(-rebuilt.built_at));
  s.scene.edit(id).shape = make_shape(surface.mesh.transformed(to_local), rebuilt);
  r.created.push_back(id);
  r.removed.push_back(id);
}

}  // namespace

void apply_operation(const op::ModeOp& o, SessionState& s, const ContourModelling&, OperationResult& r) {
  s.mode = o.mode;
  r.message = "mode: " + std::string(mode_name(o.mode));
}

// seed §3.4.
void apply_operation(const op::ContourStroke& o, SessionState& s, const ContourModelling& m, OperationResult& r) {
  s.contour_strokes.push_back(o.stroke);
  const int newest = static_cast<int>(s.contour_strokes.size()) - 1;
  const Sketch d = drawing(s.contour_strokes, m.canvas);
  // What the cleanup made of this stroke (a loop closed, a piece joined) comes first.
  std::string cleaned;
  try {
    auto f = std::make_shared<const FiguralCompletion>(complete_figure(d, m.contour.completion));
    cleaned = describe(f->cleanup, newest);
    r.message = summary(*f);
    r.completion = std::move(f);
  } catch (const UncompletableDrawing& e) {
    cleaned = describe(clean_contour_strokes(d, m.contour.completion.cleanup), newest);
    r.message = "not completable yet: " + std::string(e.what());
  }
  if (!cleaned.empty()) r.message = cleaned + "; " + r.message;
}

// seed §3.5-3.7.
void apply_operation(const op::Complete& o, SessionState& s, const ContourModelling& m, OperationResult& r) {
  if (s.contour_strokes.empty()) throw InvalidOperation("nothing is drawn in contour mode to complete");
  const ContourSurface surface = build(s.contour_strokes, o.alternative, m, r);
  const PartId id = add_contour_surface(s.scene, surface, s.contour_strokes, "contour");
  s.contour_strokes.clear();
  s.selected = id;
  r.created.push_back(id);
}

// seed §3.8.
void apply_operation(const op::ChooseAlternative& o, SessionState& s, const ContourModelling& m, OperationResult& r) {
  rebuild(s, resolve_part(o.part, s), o.alternative, {}, m, r);
}

// seed §3.8.
void apply_operation(const op::MoveControlPoint& o, SessionState& s, const ContourModelling& m, OperationResult& r) {
  const PartId id = resolve_part(o.part, s);
  const ContourPayload* payload = s.scene.part(id).contour();
  if (!payload) throw InvalidOperation("part " + std::to_string(id) + " is not a contour surface");
  rebuild(s, id, payload->alternative, with_move(payload->moves, o.move), m, r);
}

}  // namespace inkshape::core
