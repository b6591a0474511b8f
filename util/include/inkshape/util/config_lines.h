#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "inkshape/util/expected.h"

namespace inkshape::util {

/// The characters trim() removes: white space in the C locale.
inline constexpr std::string_view kBlanks = " \t\n\v\f\r";

/// `s` without leading and trailing blanks.
std::string_view trim(std::string_view s);

/// One meaningful line of a `key = value` file: a `[section]` header or an entry.
struct ConfigLine {
  std::size_t number = 0;  // 1-based line number
  bool section = false;    // a [section] header: `key` holds its name
  std::string key, value;  // trimmed
};

/// What a `key = value` file may contain.
struct ConfigSyntax {
  bool sections = false;           // [section] headers (libinput's quirks files)
  bool trailing_comments = false;  // `#` starts a comment anywhere, not only at a line's start
};

/// A kiosk config's yes/no value: `true`, `on` or `1`; `false`, `off` or `0`; nothing for anything else.
std::optional<bool> parse_config_bool(std::string_view value);

/// Splits `key = value` text (kiosk configs, quirks files) into its headers and entries; blank
/// lines and `#` comments are skipped. An error names `origin:line` and what is wrong there.
Expected<std::vector<ConfigLine>> parse_config_lines(std::string_view text, std::string_view origin,
                                                     const ConfigSyntax& syntax = {});

}  // namespace inkshape::util
