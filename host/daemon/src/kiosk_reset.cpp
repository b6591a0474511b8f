#include "inkshape/host/daemon/kiosk_reset.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <vector>

namespace inkshape::host {

bool KioskReset::due(std::size_t operations, std::chrono::duration<double> idle) const {
  return options_.idle_reset_s > 0 && operations > 0 && idle >= std::chrono::duration<double>(options_.idle_reset_s);
}

std::optional<KioskArchive> KioskReset::make_room() {
  if (options_.export_dir.empty()) return std::nullopt;
  prune(options_.archive_keep > 0 ? options_.archive_keep - 1 : 0);
  if (options_.archive_keep == 0) return std::nullopt;
  const std::string stamp = timestamp();
  return KioskArchive{"session-" + stamp + ".json", "scene-" + stamp + ".glb"};
}

std::string KioskReset::log_line(const std::optional<KioskArchive>& archive) const {
  char idle_s[32];
  std::snprintf(idle_s, sizeof idle_s, "%g", options_.idle_reset_s);
  return std::string("idle for ") + idle_s + " s: scene cleared" +
         (archive ? ", session archived as " + archive->session : std::string());
}

std::string KioskReset::status_line(const std::optional<KioskArchive>& archive) {
  return archive ? "idle: session archived as " + archive->session : "idle: scene cleared";
}

std::string KioskReset::timestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  localtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y%m%d-%H%M%S", &tm);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03d", b, static_cast<int>(ms));
  return out;
}

/// Deletes the oldest archived sessions (and their scenes) until `keep` are left.
void KioskReset::prune(std::size_t keep) const {
  namespace fs = std::filesystem;
  std::vector<std::string> stamps;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(options_.export_dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("session-", 0) == 0 && n.size() > 13 && n.ends_with(".json")) stamps.push_back(n.substr(8, n.size() - 13));
  }
  std::sort(stamps.begin(), stamps.end());
  for (std::size_t k = 0; k + keep < stamps.size(); ++k) {
    fs::remove(fs::path(options_.export_dir) / ("session-" + stamps[k] + ".json"), ec);
    fs::remove(fs::path(options_.export_dir) / ("scene-" + stamps[k] + ".glb"), ec);
  }
}

}  // namespace inkshape::host
