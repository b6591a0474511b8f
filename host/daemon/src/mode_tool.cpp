#include "inkshape/host/daemon/mode_tool.h"

#include "inkshape/core/scene/picking.h"

namespace inkshape::host {

core::Mode next_mode(core::Mode mode) {
  switch (mode) {
    case core::Mode::blobs: return core::Mode::contour;
    case core::Mode::contour: return core::Mode::curves;
    case core::Mode::curves: break;
  }
  return core::Mode::blobs;
}

void ModeTool::gesture(const Gesture& g) {
  if (const auto* e = std::get_if<gesture::Erase>(&g))
    erase(*e);
  else if (const auto* d = std::get_if<gesture::Drag>(&g))
    translate(*d);
  else if (std::holds_alternative<gesture::Complete>(g))
    complete_part();
}

void ModeTool::erase(const gesture::Erase& e) {
  const core::PartId id = core::part_at(session().scene(), session().view(), e.x, e.y);
  if (id != core::kNoPart) context_.apply(core::op::Delete{id});
}

void ModeTool::translate(const gesture::Drag& d) {
  const core::PartId id = core::part_at(session().scene(), session().view(), d.x0, d.y0);
  if (id != core::kNoPart) context_.apply(core::op::Translate{id, d.x1 - d.x0, d.y1 - d.y0, false, {d.x0, d.y0}});
}

void ModeTool::complete_part() {
  context_.sync_view();  // a merge attaches by what the view sees (seed §4.3.2)
  const core::PartId id = session().selected();
  if (id == core::kNoPart || !session().scene().contains(id)) return context_.status("select a curve or a blob to complete");
  const core::Part& part = session().scene().part(id);
  if (part.curve()) {
    context_.apply(core::op::Cylinder{id});
  } else if (part.parent != core::kNoPart && !part.contour() && !session().scene().part(part.parent).curve()) {
    context_.apply(core::op::Merge{{part.parent, id}});
  } else {
    context_.status("nothing to complete: part " + std::to_string(id) + " has no parent to merge with");
  }
}

}  // namespace inkshape::host
