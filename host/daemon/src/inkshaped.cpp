// inkshaped: the command line, config file and signals around host::Daemon (pens in, a modelling
// session, meshes out to viewers over a Unix socket and to an export folder).
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <signal.h>
#include <string>

#include <CLI/CLI.hpp>

#include "inkshape/host/daemon/daemon.h"
#include "inkshape/host/daemon/kiosk_config.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/host/recordings/trace_pen_source.h"
#include "inkshape/host/tablets/open_tablet.h"
#include "inkshape/protocol/protocol.h"
#include "inkshape/util/allocator_policy.h"
#include "inkshape/util/text_file.h"

namespace {

using namespace inkshape;
using host::LogLevel;

using Options = host::InkshapedOptions;

LogLevel g_level_for_parse(const std::string& s) {
  if (s == "error") return LogLevel::error;
  if (s == "warning") return LogLevel::warning;
  if (s == "debug") return LogLevel::debug;
  return LogLevel::info;
}

class Log {
 public:
  explicit Log(LogLevel level) : level_(level) {}
  void operator()(LogLevel l, const std::string& m) const {
    if (l > level_) return;
    static const char* names[] = {"error", "warning", "info", "debug"};
    std::lock_guard lock(mutex_);
    std::fprintf(stderr, "inkshaped: %s: %s\n", names[static_cast<int>(l)], m.c_str());
  }

 private:
  LogLevel level_;
  mutable std::mutex mutex_;
};

// The trace (--replay) or the tablets: a named node (hidraw or evdev), or every tablet now and as
// they are plugged in (hidraw where its reports decode, evdev for the others; --evdev: evdev only).
Expected<std::unique_ptr<host::PenSource>> open_source(const Options& o, const host::LogSink& log) {
  if (!o.replay.empty()) {
    auto text = util::read_text_file(o.replay);
    if (!text) return text.error();
    auto rec = host::parse_trace(*text);
    if (!rec) return make_error(o.replay + ": " + rec.error().message);
    for (const std::string& note : rec->notes) log(LogLevel::warning, o.replay + ": " + note);
    host::PlaybackOptions po;
    po.speed = o.speed;
    return std::unique_ptr<host::PenSource>(std::make_unique<host::TracePenSource>(std::move(*rec), po));
  }
  auto quirks = host::load_quirks_dir(o.quirks_dir.empty() ? host::default_quirks_dir() : o.quirks_dir);
  host::TabletOpenOptions to;
  to.quirks = quirks ? std::move(*quirks) : std::vector<host::Quirk>{};
  to.warn = [log](const std::string& m) { log(LogLevel::warning, m); };
  to.grab = o.grab;
  if (!o.serial.empty()) {
    to.serial = true;
    to.serial_rate_hz = o.serial_rate_hz;
    auto src = host::open_tablet(o.serial, to);
    if (src) log(LogLevel::info, "reading " + (*src)->devices().front().name + " on " + o.serial);
    return src;
  }
  if (!o.device.empty()) return host::open_tablet(o.device, to);
  if (!o.evdev_path.empty()) return host::open_tablet(o.evdev_path, to);
  log(LogLevel::info, o.evdev ? "reading every pen tablet through evdev; tablets plugged in later are picked up"
                              : "reading every pen tablet (hidraw, or evdev where only the kernel decodes it); "
                                "tablets plugged in later are picked up (or use --replay TRACE)");
  return host::open_every_tablet(to, o.evdev);
}

/// Where the pen comes from: a trace, a named node, or every tablet (--evdev: through evdev).
CLI::Option* add_input_options(CLI::App& app, Options& o) {
  app.add_option("--replay", o.replay,
                 "play a trace instead of reading tablets: hid-recorder, usbhid-dump, evemu, evdev-dump or libinput record");
  app.add_option("--speed", o.speed, "replay speed: 1 real time, 2 twice as fast, 0 as fast as possible")
      ->capture_default_str();
  app.add_flag("--once", o.once, "exit when the replayed trace ends (after writing the scene)");
  app.add_option("--device", o.device,
                 "the tablet's node, /dev/hidrawN or /dev/input/eventN (default: every pen tablet, as plugged in)");
  app.add_option("--serial", o.serial,
                 "a tablet whose firmware speaks inkshape's serial link: a serial device, a pty or a Unix socket "
                 "(qemu's -serial chardev), e.g. /dev/ttyACM0");
  app.add_option("--serial-rate", o.serial_rate_hz, "with --serial: set the tablet's report rate, 50-1000 Hz")
      ->check(CLI::Range(50, 1000));
  return app
      .add_option("--evdev", o.evdev_path,
                  "read tablets through their evdev nodes (the kernel's decoding), every one or the node PATH; by "
                  "default evdev is used only for tablets whose hidraw reports have no decodable pen")
      ->expected(0, 1);
}

/// The daemon's own options (README, inkshaped), after the input's.
void add_daemon_options(CLI::App& app, Options& o) {
  app.add_option("--socket", o.socket, "Unix socket viewers connect to (mode 0600)")->capture_default_str();
  app.add_option("--export", o.export_dir,
                 "folder where scene.glb, scene.obj and session.json are written after each change");
  app.add_option(
      "--config", o.config,
      "kiosk config file (key = value: canvas, active-area, pressure-curve, export, socket, log-level, "
      "quirks, device, barrel, secondary-barrel, idle-reset, archive-keep, mode, complete-after, pressure-depth, "
      "grab)");
  app.add_option("--log-level", o.log_level, "error, warning, info or debug")->capture_default_str();
  app.add_option("--canvas", o.canvas, "canvas size WxH in pixels")->capture_default_str();
  app.add_option("--quirks", o.quirks_dir, "folder of .quirks files (default: the bundled ones)");
  app.add_option("--barrel", o.barrel,
                 "what the barrel button does: drag, undo, redo, next_mode, complete, next_alternative, none")
      ->capture_default_str();
  app.add_option("--mode", o.mode, "the mode the session starts in: blobs, contour or curves (next_mode cycles them)")
      ->check(CLI::IsMember({"blobs", "contour", "curves"}))
      ->capture_default_str();
  app.add_option("--complete-after", o.complete_after_s,
                 "contour mode: complete the drawing once the pen has been away this many seconds (0: only by a "
                 "complete button, or when the input ends)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--secondary-barrel", o.secondary_barrel, "what the second button does")->capture_default_str();
  app.add_option("--idle-reset", o.idle_reset_s,
                 "kiosks: after this many seconds without the pen, archive the session in the export folder and clear "
                 "the scene (0: never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--pressure-depth", o.pressure_depth,
               "blobs: the stroke's mean pressure sets the blob's depth, 0.4 to 1.6 of the seed's (off: the seed's)");
  app.add_flag_callback("--no-grab", [&o] { o.grab = false; },
                        "leave evdev nodes ungrabbed: the desktop's cursor follows the pen too (default: grabbed "
                        "while read)");
  app.add_option("--archive-keep", o.archive_keep,
                 "archived sessions kept in the export folder; older ones are deleted")
      ->capture_default_str();
}

/// Runs the daemon until SIGINT or SIGTERM, or the end of a --once run.
int run(const Options& o) {
  // Signals are taken by the main thread only (sigtimedwait); a viewer that vanishes must not
  // kill us with SIGPIPE.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  signal(SIGPIPE, SIG_IGN);
  const Log log(g_level_for_parse(o.log_level));
  auto sink = [&log](LogLevel l, const std::string& m) { log(l, m); };
  // Each stroke's mesh reuses the last one's memory (docs/architecture.md, "Memory").
  if (auto kept = util::keep_freed_memory(); !kept) log(LogLevel::debug, kept.error().message);
  auto source = open_source(o, sink);
  if (!source) {
    log(LogLevel::error, source.error().message);
    return 1;
  }
  host::Daemon daemon(o, sink);
  if (auto s = daemon.start(std::move(*source)); !s) {
    log(LogLevel::error, s.error().message);
    return 1;
  }
  // Wait for a signal, or for the end of a --once run.
  while (!daemon.finished()) {
    timespec ts{0, 200'000'000};
    const int sig = sigtimedwait(&set, nullptr, &ts);
    if (sig == SIGINT || sig == SIGTERM) {
      log(LogLevel::info, std::string("signal ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + ": shutting down");
      break;
    }
  }
  daemon.shutdown();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inkshaped: pens in, a modelling session, meshes out to viewers (Unix socket) and an export folder"};
  Options o;
  o.socket = protocol::default_socket_path();
  CLI::Option* evdev_opt = add_input_options(app, o);
  add_daemon_options(app, o);
  // The config file is read first, so that command-line options override it.
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--config") {
      if (auto r = host::apply_kiosk_config_file(argv[i + 1], o); !r) {
        std::fprintf(stderr, "inkshaped: error: %s\n", r.error().message.c_str());
        return 2;
      }
    }
  CLI11_PARSE(app, argc, argv);
  o.evdev = evdev_opt->count() > 0;
  return run(o);
}
