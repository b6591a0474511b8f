#include "inkshape/host/daemon/blob_tool.h"

namespace inkshape::host {

void BlobTool::gesture(const Gesture& g) {
  if (const auto* d = std::get_if<gesture::Draw>(&g))
    context().apply(core::op::StrokeOp{d->stroke});
  else
    ModeTool::gesture(g);
}

}  // namespace inkshape::host
