// Kiosk soak (not part of ctest): an hour of visitors drawing and erasing, each followed by a
// walk-away longer than idle-reset, through an in-process host::Daemon exporting to a folder.
// Prints the daemon's resident memory as it goes and the export folder at the end: both must stay
// bounded (archive-keep archives, one live scene).
//   kiosk_soak [VISITORS=300] [ARCHIVE_KEEP=20]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <unistd.h>

#include "inkshape/host/daemon/daemon.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/replay/synth.h"
#include "inkshape/util/allocator_policy.h"

#include "visitors_source.h"

namespace {

using namespace inkshape;
using Clock = std::chrono::steady_clock;

/// One visitor: six closed strokes (blobs of random size and place), then two eraser taps on
/// the first two.
core::Sketch visitor(std::mt19937& rng) {
  std::uniform_real_distribution<double> x(200, 824), y(150, 618), r(25, 90);
  core::Sketch s;
  s.mode = core::Mode::blobs;
  std::vector<std::pair<double, double>> centres;
  for (int k = 0; k < 6; ++k) {
    const double cx = x(rng), cy = y(rng), rad = r(rng);
    centres.emplace_back(cx, cy);
    core::Stroke st;
    for (int i = 0; i <= 48; ++i)
      st.points.push_back({cx + rad * std::cos(2 * M_PI * i / 48), cy + 0.7 * rad * std::sin(2 * M_PI * i / 48)});
    s.strokes.push_back(st);
  }
  for (int k = 0; k < 2; ++k) {
    core::Stroke e;
    e.tool = core::Tool::eraser;
    for (int i = 0; i < 4; ++i) e.points.push_back({centres[k].first + i, centres[k].second});
    s.strokes.push_back(e);
  }
  return s;
}

long rss_kib() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  static_cast<void>(inkshape::util::keep_freed_memory());  // as inkshaped runs (docs/architecture.md, "Memory")
  const int visitors = argc > 1 ? std::atoi(argv[1]) : 300;
  const std::size_t keep = argc > 2 ? static_cast<std::size_t>(std::atoi(argv[2])) : 20;
  std::mt19937 rng(14);
  std::vector<host::Recording> traces;
  double drawing_s = 0;
  for (int v = 0; v < visitors; ++v) {
    traces.push_back(replay::synthesize_trace(visitor(rng)));
    drawing_s += static_cast<double>(traces.back().events.back().time_us) / 1e6;
  }
  const auto dir = std::filesystem::temp_directory_path() / ("inkshape_kiosk_soak_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  host::DaemonOptions o;
  o.socket = (dir / "s.sock").string();
  o.export_dir = (dir / "export").string();
  o.idle_reset_s = 0.2;
  o.archive_keep = keep;
  auto source = std::make_unique<test::VisitorsSource>(std::move(traces), std::chrono::milliseconds(400));
  test::VisitorsSource* src = source.get();
  host::Daemon daemon(o, [](host::LogLevel l, const std::string& m) {
    if (l <= host::LogLevel::warning) std::fprintf(stderr, "inkshaped: %s\n", m.c_str());
  });
  if (auto r = daemon.start(std::move(source)); !r) {
    std::fprintf(stderr, "kiosk_soak: %s\n", r.error().message.c_str());
    return 1;
  }
  std::printf("%d visitors, %.0f s of drawing (6 blobs and 2 erasures each), idle-reset %.1f s, archive-keep %zu\n",
              visitors, drawing_s, o.idle_reset_s, keep);
  const auto start = Clock::now();
  long peak = 0;
  int sample = 0;
  while (!src->done()) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const long rss = rss_kib();
    peak = std::max(peak, rss);
    if (++sample % 15 == 0)
      std::printf("  %4.0f s: VmRSS %ld KiB\n", std::chrono::duration<double>(Clock::now() - start).count(), rss);
    std::fflush(stdout);
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the last visitor's reset
  daemon.shutdown();
  std::size_t files = 0, bytes = 0, archives = 0;
  for (const auto& e : std::filesystem::directory_iterator(o.export_dir)) {
    ++files;
    bytes += std::filesystem::file_size(e.path());
    archives += e.path().filename().string().rfind("session-", 0) == 0;
  }
  std::printf(
      "done in %.0f s; VmRSS peak %ld KiB, at the end %ld KiB; export folder: %zu files (%zu archived sessions), %.1f "
      "MB\n",
      std::chrono::duration<double>(Clock::now() - start).count(), peak, rss_kib(), files, archives,
      static_cast<double>(bytes) / 1e6);
  std::filesystem::remove_all(dir);
  return archives <= keep ? 0 : 1;
}
