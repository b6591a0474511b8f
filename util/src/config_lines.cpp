#include "inkshape/util/config_lines.h"

namespace inkshape::util {

std::string_view trim(std::string_view s) {
  const std::size_t a = s.find_first_not_of(kBlanks);
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(kBlanks) - a + 1);
}

std::optional<bool> parse_config_bool(std::string_view value) {
  if (value == "true" || value == "on" || value == "1") return true;
  if (value == "false" || value == "off" || value == "0") return false;
  return std::nullopt;
}

Expected<std::vector<ConfigLine>> parse_config_lines(std::string_view text, std::string_view origin,
                                                     const ConfigSyntax& syntax) {
  std::vector<ConfigLine> out;
  std::size_t number = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (syntax.trailing_comments) line = line.substr(0, line.find('#'));
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    auto err = [&](const std::string& what) {
      return make_error(std::string(origin) + ":" + std::to_string(number) + ": " + what);
    };
    if (syntax.sections && line.front() == '[') {
      if (line.back() != ']') return err("section header must end with ']'");
      out.push_back({number, true, std::string(line.substr(1, line.size() - 2)), {}});
      continue;
    }
    if (syntax.sections && out.empty()) return err("key outside a [section]");
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) return err("expected key = value");
    out.push_back({number, false, std::string(trim(line.substr(0, eq))), std::string(trim(line.substr(eq + 1)))});
  }
  return out;
}

}  // namespace inkshape::util
