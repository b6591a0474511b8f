#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "inkshape/core/io/sketch_json.h"
#include "inkshape/core/sketch/errors.h"
#include "inkshape/host/hidapi/hid_pen_source.h"
#include "inkshape/host/recordings/recording.h"
#include "inkshape/replay/synth.h"
#include "inkshape/replay/trace_decode.h"
#include "inkshape/util/text_file.h"
#include "inkshape/viewer/ink_image.h"

#include "fail.h"
#include "tablet_commands.h"

namespace {

using inkshape::Error;
using inkshape::Expected;
using inkshape::make_error;
using nlohmann::json;
namespace host = inkshape::host;
namespace replay = inkshape::replay;
namespace core = inkshape::core;
namespace util = inkshape::util;

using inkshape::replay::fail;

struct CommonOptions {
  std::string trace;
  std::string descriptor_file;
  std::string vid_pid;
  std::string quirks_dir;
  std::string canvas = "1024x768";
  bool json = false;
};

void add_common(CLI::App* app, CommonOptions& o) {
  app->add_option("TRACE", o.trace, "trace: hid-recorder, usbhid-dump, evemu, evdev-dump or libinput record")->required();
  app->add_option("--descriptor", o.descriptor_file,
                  "report descriptor to use instead of the trace's (hex bytes, or usbhid-dump DESCRIPTOR output)");
  app->add_option("--vid-pid", o.vid_pid, "VVVV:PPPP to assume where the trace has none (usbhid-dump), for quirks");
  app->add_option("--quirks", o.quirks_dir, "folder of .quirks files (default: the bundled ones)");
  app->add_option("--canvas", o.canvas, "canvas size in pixels, WxH")->capture_default_str();
  app->add_flag("--json", o.json, "machine-readable output");
}

Expected<replay::DecodeOptions> make_decode_options(const CommonOptions& o) {
  replay::DecodeOptions d;
  int w = 0, h = 0;
  if (std::sscanf(o.canvas.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 16384 || h > 16384)
    return make_error("--canvas needs WxH between 16 and 16384, got \"" + o.canvas + "\"");
  d.normalizer.canvas = {w, h};
  auto quirks = host::load_quirks_dir(o.quirks_dir.empty() ? host::default_quirks_dir() : o.quirks_dir);
  if (!quirks) return quirks.error();
  d.quirks = std::move(*quirks);
  if (!o.descriptor_file.empty()) {
    auto text = util::read_text_file(o.descriptor_file);
    if (!text) return text.error();
    // Either plain hex or a usbhid-dump with a DESCRIPTOR block.
    if (host::detect_trace_format(*text) == host::TraceFormat::usbhid_dump) {
      auto rec = host::parse_usbhid_dump(*text);
      if (!rec) return make_error(o.descriptor_file + ": " + rec.error().message);
      for (const auto& dev : rec->devices)
        if (!dev.descriptor.empty()) {
          d.overrides.descriptor = dev.descriptor;
          break;
        }
    } else {
      auto bytes = host::parse_hex_bytes(*text);
      if (!bytes) return make_error(o.descriptor_file + ": " + bytes.error().message);
      d.overrides.descriptor = std::move(*bytes);
    }
    if (!d.overrides.descriptor || d.overrides.descriptor->empty())
      return make_error(o.descriptor_file + ": no descriptor bytes");
  }
  if (!o.vid_pid.empty()) {
    unsigned v = 0, p = 0;
    if (std::sscanf(o.vid_pid.c_str(), "%x:%x", &v, &p) != 2 || v > 0xFFFF || p > 0xFFFF)
      return make_error("--vid-pid needs VVVV:PPPP in hex, got \"" + o.vid_pid + "\"");
    d.overrides.vendor_id = static_cast<std::uint16_t>(v);
    d.overrides.product_id = static_cast<std::uint16_t>(p);
  }
  return d;
}

Expected<host::Recording> load_recording(const std::string& path) {
  auto text = util::read_text_file(path);
  if (!text) return text.error();
  auto rec = host::parse_trace(*text);
  if (!rec) return make_error(path + ": " + rec.error().message);
  for (const std::string& note : rec->notes) std::fprintf(stderr, "note: %s: %s\n", path.c_str(), note.c_str());
  return rec;
}

json field_json(const std::optional<host::FieldLocation>& f) {
  if (!f) return nullptr;
  json j = {{"bit_offset", f->bit_offset},
            {"bits", f->bit_size},
            {"signed", f->is_signed},
            {"logical", {f->logical_min, f->logical_max}}};
  if (f->physical_min && f->physical_max) j["physical"] = {*f->physical_min, *f->physical_max};
  return j;
}

json info_json(const host::Recording& rec, const replay::TraceDecode& td) {
  json devs = json::array();
  for (std::size_t i = 0; i < rec.devices.size(); ++i) {
    const replay::DeviceDecode& dd = td.devices[i];
    std::size_t reports = 0;
    for (const auto& e : rec.events) reports += e.device == i ? 1 : 0;
    char vp[16];
    std::snprintf(vp, sizeof vp, "%04x:%04x", dd.info.vendor_id, dd.info.product_id);
    json d = {{"index", i},
              {"name", dd.info.name},
              {"vid_pid", vp},
              {"bus", dd.info.bus},
              {"descriptor_bytes", dd.info.report_descriptor.size()},
              {"reports", reports}};
    if (dd.info.interface >= 0) d["interface"] = dd.info.interface;
    if (!dd.error.empty()) d["pen"] = nullptr, d["why_no_pen"] = dd.error;
    if (dd.resolved) {
      json pen = {{"collection", dd.resolved->layout.application}, {"quirks", dd.resolved->quirks_applied}};
      bool in_mm = false;
      const host::TabletArea area = host::tablet_extent(dd.resolved->layout, &in_mm);
      pen["size"] = {{"width", area.width}, {"height", area.height}, {"unit", in_mm ? "mm" : "logical"}};
      json reps = json::array();
      for (const host::PenReportLayout& r : dd.resolved->layout.reports) {
        json rj = {{"report_id", r.report_id}, {"bytes", r.report_bytes}, {"source", r.source}};
        const std::pair<const char*, const std::optional<host::FieldLocation>*> fields[] = {
            {"x", &r.x},           {"y", &r.y},           {"pressure", &r.pressure},
            {"tilt_x", &r.tilt_x}, {"tilt_y", &r.tilt_y}, {"in_range", &r.in_range},
            {"tip", &r.tip},       {"barrel", &r.barrel}, {"secondary_barrel", &r.secondary_barrel},
            {"invert", &r.invert}, {"eraser", &r.eraser}};
        for (const auto& [name, f] : fields)
          if (*f) rj[name] = field_json(*f);
        reps.push_back(rj);
      }
      pen["reports"] = reps;
      d["pen"] = pen;
    }
    devs.push_back(d);
  }
  return {{"devices", devs}, {"events", rec.events.size()}, {"duration_s", rec.duration_s()}};
}

void print_info(const json& j) {
  std::printf("%zu device(s), %zu report(s), %.3f s\n", j["devices"].size(), j["events"].get<std::size_t>(),
              j["duration_s"].get<double>());
  for (const json& d : j["devices"]) {
    std::printf("\ndevice %zu: %s\n  vid:pid %s  bus 0x%x  descriptor %zu bytes  reports %zu\n",
                d["index"].get<std::size_t>(), d["name"].get<std::string>().c_str(),
                d["vid_pid"].get<std::string>().c_str(), d["bus"].get<unsigned>(),
                d["descriptor_bytes"].get<std::size_t>(), d["reports"].get<std::size_t>());
    if (d["pen"].is_null()) {
      std::printf("  no pen: %s\n", d["why_no_pen"].get<std::string>().c_str());
      continue;
    }
    const json& pen = d["pen"];
    std::printf("  pen: %s, %.2f x %.2f %s\n", pen["collection"].get<std::string>().c_str(),
                pen["size"]["width"].get<double>(), pen["size"]["height"].get<double>(),
                pen["size"]["unit"].get<std::string>().c_str());
    for (const json& q : pen["quirks"]) std::printf("  quirk: %s\n", q.get<std::string>().c_str());
    for (const json& r : pen["reports"]) {
      std::printf("  report %u (%zu bytes, %s)\n", r["report_id"].get<unsigned>(), r["bytes"].get<std::size_t>(),
                  r["source"].get<std::string>().c_str());
      for (const auto& [key, f] : r.items()) {
        if (!f.is_object()) continue;
        std::printf("    %-17s bit %4u, %2u bit%s%s, logical %lld..%lld", key.c_str(), f["bit_offset"].get<unsigned>(),
                    f["bits"].get<unsigned>(), f["bits"].get<unsigned>() == 1 ? "" : "s",
                    f["signed"].get<bool>() ? " signed" : "", f["logical"][0].get<long long>(),
                    f["logical"][1].get<long long>());
        if (f.contains("physical"))
          std::printf(", physical %.4g..%.4g %s", f["physical"][0].get<double>(), f["physical"][1].get<double>(),
                      key.rfind("tilt", 0) == 0 ? "deg" : "mm");
        std::printf("\n");
      }
    }
  }
}

int cmd_info(const CommonOptions& o) {
  auto rec = load_recording(o.trace);
  if (!rec) return fail(rec.error().message);
  auto opts = make_decode_options(o);
  if (!opts) return fail(opts.error().message);
  const replay::TraceDecode td = replay::decode_trace(*rec, *opts);
  const json j = info_json(*rec, td);
  if (o.json)
    std::cout << j.dump(2) << "\n";
  else
    print_info(j);
  return 0;
}

int cmd_strokes(const CommonOptions& o, const std::string& out, const std::string& png) {
  auto rec = load_recording(o.trace);
  if (!rec) return fail(rec.error().message);
  auto opts = make_decode_options(o);
  if (!opts) return fail(opts.error().message);
  const replay::TraceDecode td = replay::decode_trace(*rec, *opts);
  if (td.pen_devices() == 0) {
    std::string why;
    for (const auto& d : td.devices) why += "\n  device \"" + d.info.name + "\": " + d.error;
    return fail(o.trace + ": no device with a pen" + why);
  }
  json summary = json::array();
  for (const auto& d : td.devices) {
    if (!d.error.empty()) continue;
    json s = {{"name", d.info.name},
              {"reports", d.stats.reports},
              {"pen_reports", d.stats.pen_reports},
              {"other_reports", d.stats.other_reports},
              {"bad_reports", d.stats.bad_reports},
              {"strokes", d.strokes},
              {"cancelled", d.cancelled},
              {"in_range", d.in_range_mode},
              {"report_errors", d.report_errors}};
    summary.push_back(s);
    if (!o.json) {
      // Only a bit read otherwise than the descriptor declares is worth a word.
      const std::string in_range = d.in_range_mode.empty() || d.in_range_mode == "normal"
                                       ? std::string()
                                       : "; In Range bit read " + d.in_range_mode;
      std::fprintf(stderr, "%s: %zu reports (%zu pen, %zu other, %zu malformed), %zu strokes, %zu cancelled%s\n",
                   d.info.name.c_str(), d.stats.reports, d.stats.pen_reports, d.stats.other_reports,
                   d.stats.bad_reports, d.strokes, d.cancelled, in_range.c_str());
      for (const auto& e : d.report_errors) std::fprintf(stderr, "  malformed report: %s\n", e.c_str());
    }
  }
  const std::string doc = core::to_sketch_json(td.sketch);
  if (!out.empty()) {
    if (auto r = util::write_file_atomic(out, doc + "\n"); !r) return fail(r.error().message);
  }
  if (!png.empty()) {
    if (auto r = inkshape::viewer::write_png(inkshape::viewer::draw_sketch(td.sketch), png); !r)
      return fail(r.error().message);
  }
  if (o.json)
    std::cout << json{{"devices", summary}, {"sketch", json::parse(doc)}}.dump() << "\n";
  else if (out.empty())
    std::cout << doc << "\n";
  return 0;
}

int cmd_synth(const std::string& sketch_path, const std::string& out, unsigned rate, double away_s,
              const std::vector<std::size_t>& barrel) {
  auto text = util::read_text_file(sketch_path);
  if (!text) return fail(text.error().message);
  try {
    const core::Sketch sketch = core::parse_sketch_json(*text);
    replay::SynthOptions so;
    if (rate < 10 || rate > 2000) return fail("--rate must be 10..2000 Hz");
    so.rate_hz = static_cast<std::uint16_t>(rate);
    so.away_s = away_s;
    for (std::size_t k : barrel) {
      if (k == 0) return fail("--barrel counts strokes from 1");
      so.barrel_strokes.push_back(k - 1);
    }
    const host::Recording rec = replay::synthesize_trace(sketch, so);
    if (auto r = util::write_file_atomic(out, host::write_hid_recording(rec)); !r) return fail(r.error().message);
    std::fprintf(stderr, "synth: %zu strokes -> %zu reports, %.2f s, %s\n", sketch.strokes.size(), rec.events.size(),
                 rec.duration_s(), out.c_str());
  } catch (const core::InvalidInput& e) {
    return fail(sketch_path + ": " + e.what());
  }
  return 0;
}

/// `record`'s subcommand and options, into `rec`.
CLI::App* add_record(CLI::App& app, inkshape::replay::RecordOptions& rec) {
  auto* record = app.add_subcommand(
      "record", "capture a real tablet into a hid-recorder trace (an evdev node as the digitizer it is read as)");
  auto* dev_opt =
      record->add_option("--device", rec.device, "hidraw or evdev path, e.g. /dev/hidraw3, /dev/input/event5");
  auto* vp_opt = record->add_option("--vid-pid", rec.vid_pid, "VVVV:PPPP");
  auto* serial_opt = record->add_option(
      "--serial", rec.serial,
      "a tablet on inkshape's serial link: a serial device, a pty or qemu's Unix-socket chardev (ends when it closes)");
  record->add_option("--serial-rate", rec.serial_rate_hz, "with --serial: set the report rate, 50-1000 Hz")
      ->check(CLI::Range(50, 1000));
  dev_opt->excludes(vp_opt);
  serial_opt->excludes(dev_opt)->excludes(vp_opt);
  record->add_option("-o,--output", rec.output, "trace to write")->required();
  record->add_option("--seconds", rec.seconds, "stop after this long (default: until interrupted)");
  return record;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"inkshape-replay: read, decode, synthesize and record HID traces of pen tablets"};
  app.require_subcommand(1);

  CommonOptions info_opts;
  auto* info = app.add_subcommand(
      "info", "devices, VID:PID, every pen field with logical and physical ranges, report count, duration");
  add_common(info, info_opts);

  CommonOptions strokes_opts;
  std::string strokes_out, strokes_png;
  auto* strokes = app.add_subcommand(
      "strokes", "run the whole host pipeline (decode, quirks, normalize, strokes) and write sketch/1 JSON");
  add_common(strokes, strokes_opts);
  strokes->add_option("-o,--output", strokes_out, "sketch/1 JSON to write (default: standard output)");
  strokes->add_option("--png", strokes_png, "also draw the strokes into this PNG");

  std::string synth_in, synth_out;
  unsigned synth_rate = 200;
  double synth_away = 0.25;
  auto* synth = app.add_subcommand(
      "synth", "drive the reference firmware model along a sketch's strokes and write a hid-recorder trace");
  synth->add_option("SKETCH", synth_in, "sketch/1 JSON")->required();
  synth->add_option("-o,--output", synth_out, "trace to write")->required();
  synth->add_option("--rate", synth_rate, "report rate in Hz")->capture_default_str();
  std::vector<std::size_t> synth_barrel;
  synth->add_option("--barrel", synth_barrel, "strokes (1 the first) drawn with the barrel button held: drags");
  synth->add_option("--away", synth_away, "seconds the pen is out of range between strokes")
      ->check(CLI::Range(0.05, 60.0))
      ->capture_default_str();

  inkshape::replay::RecordOptions rec;
  CLI::App* record = add_record(app, rec);

  bool devices_json = false;
  auto* devices = app.add_subcommand(
      "devices", "list connected pen tablets (hidraw and evdev nodes) and whether you may open them");
  devices->add_flag("--json", devices_json, "machine-readable output");

  CLI11_PARSE(app, argc, argv);
  try {
    if (info->parsed()) return cmd_info(info_opts);
    if (strokes->parsed()) return cmd_strokes(strokes_opts, strokes_out, strokes_png);
    if (synth->parsed()) return cmd_synth(synth_in, synth_out, synth_rate, synth_away, synth_barrel);
    if (record->parsed()) {
      if (rec.device.empty() && rec.vid_pid.empty() && rec.serial.empty())
        return fail("record needs --device PATH, --vid-pid VID:PID or --serial PATH");
      return inkshape::replay::record_command(rec);
    }
    if (devices->parsed()) return inkshape::replay::devices_command(devices_json);
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what());
  }
  return 0;
}
