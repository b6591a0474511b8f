// inkshaped: the command line, config file and signals around host::Daemon (pens in, a modelling
// session, meshes out to viewers over a Unix socket and to an export folder).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <mutex>
#include <signal.h>
#include <string>

#include <CLI/CLI.hpp>

#include "inkshape/host/daemon/daemon.h"
#include "inkshape/host/pen/quirks.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/host/recordings/trace_pen_source.h"
#include "inkshape/host/tablets/open_tablet.h"
#include "inkshape/protocol/protocol.h"
#include "inkshape/util/config_lines.h"
#include "inkshape/util/text_file.h"

namespace {

using namespace inkshape;
using host::LogLevel;

struct Options : host::DaemonOptions {
  std::string replay;
  double speed = 1.0;
  std::string config;
  std::string log_level = "info";
  std::string device;
  bool evdev = false;                // --evdev: read tablets through their evdev nodes only
  std::string evdev_path;            // --evdev PATH: that node only
  std::string serial;                // --serial PATH: a tablet on a serial link (docs/serial_link.md)
  std::uint16_t serial_rate_hz = 0;  // --serial-rate: its report rate (0: the tablet's own)
  bool grab = true;                  // evdev nodes are grabbed while read (--no-grab, kiosk grab = no)
};

LogLevel g_level_for_parse(const std::string& s) {
  if (s == "error") return LogLevel::error;
  if (s == "warning") return LogLevel::warning;
  if (s == "debug") return LogLevel::debug;
  return LogLevel::info;
}

/// The four numbers of an active-area or pressure-curve line, checked for their key.
Expected<void> apply_four_numbers(const std::string& k, const std::string& v, Options& o) {
  double a, b, c, d;
  if (std::sscanf(v.c_str(), "%lf , %lf , %lf , %lf", &a, &b, &c, &d) != 4)
    return make_error(k + " needs four numbers a, b, c, d");
  if (k == "active-area") {
    if (c <= a || d <= b) return make_error("active-area needs x0, y0, x1, y1 with x1 > x0, y1 > y0");
    o.active_area = host::TabletArea{a, b, c - a, d - b};
    return Ok{};
  }
  if (a < 0 || a > 1 || c < 0 || c > 1 || b < 0 || b > 1 || d < 0 || d > 1)
    return make_error("pressure-curve control points lie in [0, 1]");
  o.pressure_curve = host::PressureCurve{a, b, c, d};
  return Ok{};
}

/// idle-reset and complete-after (seconds, >= 0) and archive-keep (a count).
Expected<void> apply_kiosk_number(const std::string& k, const std::string& v, Options& o) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || !(x >= 0) || x > 1e9)
    return make_error(k + " needs a number >= 0, got \"" + v + "\"");
  if (k == "idle-reset")
    o.idle_reset_s = x;
  else if (k == "complete-after")
    o.complete_after_s = x;
  else if (x != static_cast<double>(static_cast<std::size_t>(x)))
    return make_error("archive-keep needs a whole number");
  else
    o.archive_keep = static_cast<std::size_t>(x);
  return Ok{};
}

/// Kiosk config: "key = value" lines, # comments; keys are the long option names. Errors name
/// the file and line.
Expected<void> apply_config(const std::string& path, Options& o) {
  auto text = util::read_text_file(path);
  if (!text) return make_error("cannot open config " + path);
  auto lines = util::parse_config_lines(*text, path, {.trailing_comments = true});
  if (!lines) return lines.error();
  const std::pair<const char*, std::string Options::*> strings[] = {
      {"canvas", &Options::canvas},     {"export", &Options::export_dir},
      {"socket", &Options::socket},     {"log-level", &Options::log_level},
      {"quirks", &Options::quirks_dir}, {"device", &Options::device},
      {"barrel", &Options::barrel},     {"secondary-barrel", &Options::secondary_barrel},
      {"mode", &Options::mode}};
  for (const util::ConfigLine& line : *lines) {
    const std::string where = path + ":" + std::to_string(line.number) + ": ";
    const auto* text_key =
        std::find_if(std::begin(strings), std::end(strings), [&](const auto& e) { return line.key == e.first; });
    if (text_key != std::end(strings)) {
      o.*(text_key->second) = line.value;
    } else if (line.key == "pressure-depth" || line.key == "grab") {
      const auto on = util::parse_config_bool(line.value);
      if (!on) return make_error(where + line.key + " needs on or off (or true, false)");
      (line.key == "grab" ? o.grab : o.pressure_depth) = *on;
    } else if (line.key == "fullscreen") {
      // The viewer's key (inkshape-view --config reads it); checked here so a typo is an error.
      if (!util::parse_config_bool(line.value)) return make_error(where + "fullscreen needs true or false");
    } else if (line.key == "idle-reset" || line.key == "archive-keep" || line.key == "complete-after") {
      if (auto r = apply_kiosk_number(line.key, line.value, o); !r) return make_error(where + r.error().message);
    } else if (line.key == "active-area" || line.key == "pressure-curve") {
      if (auto r = apply_four_numbers(line.key, line.value, o); !r) return make_error(where + r.error().message);
    } else {
      return make_error(where + "unknown key \"" + line.key + "\"");
    }
  }
  return Ok{};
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
      if (auto r = apply_config(argv[i + 1], o); !r) {
        std::fprintf(stderr, "inkshaped: error: %s\n", r.error().message.c_str());
        return 2;
      }
    }
  CLI11_PARSE(app, argc, argv);
  o.evdev = evdev_opt->count() > 0;
  return run(o);
}
