#pragma once

#include <string>

#include "inkshape/core/completion/figural_completion.h"

namespace inkshape::cli {

/// `complete --svg`, as the seed's Figure 3.18 draws it: visible contours black, hidden label 1
/// blue, label 2 red, tees green, cusps orange, hidden cusps magenta; one panel per configuration.
std::string completion_svg(const core::FiguralCompletion& f, const core::Canvas& canvas);

}  // namespace inkshape::cli
