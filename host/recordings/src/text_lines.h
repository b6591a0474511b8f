#pragma once

#include <cctype>
#include <cstddef>
#include <string_view>

#include "inkshape/util/config_lines.h"

// Small line and number helpers shared by the trace readers.
namespace inkshape::host::text {

using util::trim;

inline int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Iterates over the lines of a text, counting them (1-based); handles \r\n.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = stop + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

inline bool parse_decimal(std::string_view s, std::size_t& out) {
  if (s.empty() || s.size() > 9) return false;
  out = 0;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    out = out * 10 + static_cast<std::size_t>(c - '0');
  }
  return true;
}

inline bool parse_hex_token(std::string_view& s, unsigned& out) {
  s = trim(s);
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) s.remove_prefix(2);
  std::size_t i = 0;
  out = 0;
  while (i < s.size() && hex_digit(s[i]) >= 0) {
    if (i >= 8) return false;
    out = out * 16 + static_cast<unsigned>(hex_digit(s[i]));
    ++i;
  }
  if (i == 0) return false;
  s.remove_prefix(i);
  return true;
}

inline bool parse_hex_triple(std::string_view s, unsigned& a, unsigned& b, unsigned& c) {
  return parse_hex_token(s, a) && parse_hex_token(s, b) && parse_hex_token(s, c) && trim(s).empty();
}

}  // namespace inkshape::host::text
