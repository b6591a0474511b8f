#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "inkshape/host/evdev/evdev_nodes.h"

namespace inkshape::test {

/// A sysfs input tree of the kind the kernel makes: eventN/device/{name,id/*,capabilities/*,properties}.
class FakeSysfs {
 public:
  FakeSysfs() : root_(std::filesystem::temp_directory_path() / ("inkshape_sysfs_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(root_);
  }
  ~FakeSysfs() { std::filesystem::remove_all(root_); }
  void add(const std::string& event, const std::string& name, const std::string& key, const std::string& abs,
           const std::string& props = "0", const std::string& vendor = "056a", const std::string& product = "0374") {
    const auto dev = root_ / event / "device";
    std::filesystem::create_directories(dev / "id");
    std::filesystem::create_directories(dev / "capabilities");
    std::ofstream(dev / "name") << name << "\n";
    std::ofstream(dev / "id" / "bustype") << "0003\n";
    std::ofstream(dev / "id" / "vendor") << vendor << "\n";
    std::ofstream(dev / "id" / "product") << product << "\n";
    std::ofstream(dev / "capabilities" / "key") << key << "\n";
    std::ofstream(dev / "capabilities" / "abs") << abs << "\n";
    std::ofstream(dev / "properties") << props << "\n";
  }
  void remove(const std::string& event) { std::filesystem::remove_all(root_ / event); }
  host::EvdevScanOptions options() const { return {root_.string(), "/dev/input"}; }

 private:
  std::filesystem::path root_;
};

// The key bitmask of a Wacom pen node: BTN_TOOL_PEN (320), BTN_TOOL_RUBBER (321), BTN_TOUCH (330),
// BTN_STYLUS (331), BTN_STYLUS2 (332) are bits 0, 1, 10, 11, 12 of the sixth 64-bit word.
constexpr const char* kPenKeys = "1c03 0 0 0 0 0";
// ABS_X, ABS_Y, ABS_PRESSURE (24), ABS_TILT_X (26), ABS_TILT_Y (27).
constexpr const char* kPenAbs = "d000003";

}  // namespace inkshape::test
