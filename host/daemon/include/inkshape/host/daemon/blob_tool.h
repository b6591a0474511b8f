#pragma once

#include "inkshape/host/daemon/mode_tool.h"

namespace inkshape::host {

/// Blobs mode (seed ch. 4): a tip stroke inflates into a blob, attached to the part it overlaps;
/// the eraser, drags and complete as in every mode (ModeTool).
class BlobTool final : public ModeTool {
 public:
  using ModeTool::ModeTool;
  /// A drawn stroke becomes a blob; everything else as in every mode.
  void gesture(const Gesture& g) override;
};

}  // namespace inkshape::host
