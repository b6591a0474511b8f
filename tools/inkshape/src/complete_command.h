#pragma once

#include <string>

#include "cli_output.h"

namespace inkshape::cli {

/// Options of `inkshape complete`.
struct CompleteFlags {
  bool as_json = false;
  std::string svg;  // the configurations drawn (Figure 3.18), when set
  int alternatives = 3;
  int beam = 3;
};

/// `inkshape complete`: figural completion of a contour drawing (seed §3.4): its tees and cusps,
/// and the best configurations of hidden contours with their Huffman labels, as text or JSON.
int complete_command(const std::string& path, const CompleteFlags& flags);

}  // namespace inkshape::cli
