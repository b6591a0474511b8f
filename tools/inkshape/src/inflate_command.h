#pragma once

#include <string>

#include "cli_output.h"

namespace inkshape::cli {

/// Options of `inflate` that only contour mode reads.
struct ContourFlags {
  int alternative = 1;  // 1-based, as `complete` numbers them
  std::string inflation = "energy";
  bool remesh = false;
  bool flat_rings = false;  // no ring tilted into its most compact plane (docs/contour_surfaces.md §5)
  bool given = false;  // one of them was on the command line
};

/// `inkshape inflate`: a sketch/1 document's strokes as blobs with automatic hierarchy (seed
/// ch. 4), or its contour drawing completed into one smooth closed surface (seed ch. 3).
int inflate_command(const std::string& path, const std::string& mode, const ContourFlags& contour,
                    bool pressure_depth, const Outputs& out);

}  // namespace inkshape::cli
