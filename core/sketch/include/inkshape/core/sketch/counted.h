#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace inkshape::core {

/// "1 tee", "2 tees": a count and its noun, for the messages users read (status lines, reports).
/// `plural` is the noun's plural when it is not the noun with an "s".
std::string counted(std::size_t n, std::string_view noun, std::string_view plural = {});

}  // namespace inkshape::core
