#include "inkshape/core/sketch/sketch.h"

#include <array>
#include <utility>

namespace inkshape::core {

namespace {
constexpr std::array<std::pair<Mode, std::string_view>, 3> kModeNames = {{
    {Mode::contour, "contour"},
    {Mode::blobs, "blobs"},
    {Mode::curves, "curves"},
}};
}  // namespace

std::string_view mode_name(Mode mode) {
  for (const auto& [m, name] : kModeNames)
    if (m == mode) return name;
  return "contour";
}

std::optional<Mode> parse_mode(std::string_view name) {
  for (const auto& [m, n] : kModeNames)
    if (n == name) return m;
  return std::nullopt;
}

}  // namespace inkshape::core
