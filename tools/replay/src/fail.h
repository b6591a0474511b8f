#pragma once

#include <iostream>
#include <string>

namespace inkshape::replay {

/// The tool's error line, "inkshape-replay: WHAT" on standard error; returns the exit status 1.
inline int fail(const std::string& what) {
  std::cerr << "inkshape-replay: " << what << "\n";
  return 1;
}

}  // namespace inkshape::replay
