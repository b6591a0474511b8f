#include "inkshape/core/scene/session_state.h"

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

PartId resolve_part(PartId part, const SessionState& s) {
  const PartId id = part == kNoPart ? s.selected : part;
  if (id == kNoPart) throw InvalidOperation("no part is selected");
  if (!s.scene.contains(id)) throw InvalidOperation("no part " + std::to_string(id));
  return id;
}

}  // namespace inkshape::core
