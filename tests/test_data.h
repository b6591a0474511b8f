#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "inkshape/host/hid/report_descriptor.h"
#include "inkshape/util/text_file.h"

namespace inkshape::test {

inline std::string data_path(const std::string& rel) { return std::string(INKSHAPE_TEST_DATA) + "/" + rel; }

inline std::string read_file(const std::string& rel) {
  auto t = util::read_text_file(data_path(rel));
  if (!t) throw std::runtime_error(t.error().message);
  return *t;
}

/// A file by its full path (files a test wrote).
inline std::string read_file_abs(const std::string& path) {
  auto t = util::read_text_file(path);
  if (!t) throw std::runtime_error(t.error().message);
  return *t;
}

inline std::vector<std::uint8_t> descriptor(const std::string& name) {
  auto b = host::parse_hex_bytes(read_file("hid/rdesc/" + name));
  if (!b) throw std::runtime_error(b.error().message);
  return *b;
}

inline std::vector<std::string> files_in(const std::string& rel, const std::string& ext) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(data_path(rel)))
    if (e.path().string().ends_with(ext)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace inkshape::test
