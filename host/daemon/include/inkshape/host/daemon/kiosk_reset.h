#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

namespace inkshape::host {

struct KioskResetOptions {
  double idle_reset_s = 0;   // 0: never
  std::size_t archive_keep = 20;
  std::string export_dir;    // empty: nothing is archived
};

/// The names one archived session is written under (in the export folder).
struct KioskArchive {
  std::string session;  // session-<stamp>.json
  std::string scene;    // scene-<stamp>.glb
};

/// Kiosks' idle reset (README, kiosk config `idle-reset`, `archive-keep`): after idle_reset_s
/// without the pen, the session is archived under a sortable timestamp in the export folder, the
/// archives past archive_keep are deleted, and the scene is cleared (the daemon does that).
class KioskReset {
 public:
  explicit KioskReset(KioskResetOptions options) : options_(std::move(options)) {}

  /// Whether a session of `operations` operations, with the pen away for `idle`, is reset now.
  bool due(std::size_t operations, std::chrono::duration<double> idle) const;
  /// Deletes the oldest archives so that one more leaves archive_keep, and names the new one;
  /// nothing when there is no export folder or archive_keep is 0 (the old archives still go).
  std::optional<KioskArchive> make_room();
  /// What the log says of a reset.
  std::string log_line(const std::optional<KioskArchive>& archive) const;
  /// What the status line says of a reset.
  static std::string status_line(const std::optional<KioskArchive>& archive);
  /// Local time to the millisecond, sortable: 20261216-181230.123.
  static std::string timestamp();

 private:
  void prune(std::size_t keep) const;
  KioskResetOptions options_;
};

}  // namespace inkshape::host
