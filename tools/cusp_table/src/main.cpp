// inkshape-cusp-table: computes the hidden-cusp table of seed §3.4.3 from random walks, offline.
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "inkshape/core/completion/hidden_cusp_table.h"
#include "inkshape/cusp_table/meeting_search.h"
#include "inkshape/cusp_table/walk_field.h"
#include "inkshape/util/text_file.h"

namespace {

using nlohmann::json;
namespace core = inkshape::core;
namespace ct = inkshape::cusp_table;
using Clock = std::chrono::steady_clock;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr char kCheckpointMagic[] = "inkshape-cusp-table-checkpoint 1\n";

struct Config {
  std::string output, checkpoint;
  bool resume = false;
  core::RandomWalkModel model;
  ct::WalkFieldGrid grid;
  int alpha_bins = 72, phi_bins = 72;
  std::vector<double> scales{6, 12, 24, 48, 96};
  unsigned long long min_walks = 1'000'000, max_walks = 32'000'000;
  double tolerance = 0.02;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int probe = 12;  // the convergence check looks at probe x probe cells of every scale
  ct::MeetingSearchOptions search;
};

// Where the run is: walks done, convergence so far, table cells done.
struct Progress {
  std::vector<core::HiddenCuspEntry> previous_probe;
  json history = json::array();
  bool converged = false;
  std::vector<core::HiddenCuspEntry> table;
  std::size_t table_done = 0;
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

json entries_json(const std::vector<core::HiddenCuspEntry>& e) {
  json a = json::array();
  for (const auto& x : e) a.push_back({x.x, x.y, x.theta, x.log_p});
  return a;
}
std::vector<core::HiddenCuspEntry> entries_of(const json& a) {
  std::vector<core::HiddenCuspEntry> e;
  for (const auto& x : a) e.push_back({x[0].get<float>(), x[1].get<float>(), x[2].get<float>(), x[3].get<float>()});
  return e;
}

json config_json(const Config& c) {
  return {{"step_px", c.model.step_px},
          {"sigma", c.model.sigma},
          {"mean_steps", c.model.mean_steps},
          {"grid", {c.grid.x_min, c.grid.x_max, c.grid.y_max, c.grid.theta_bins, c.grid.side_steps}},
          {"alpha_bins", c.alpha_bins},
          {"phi_bins", c.phi_bins},
          {"scales", c.scales},
          {"probe", c.probe},
          {"min_distance", c.search.min_distance},
          {"branch_margin", c.search.branch_margin}};
}

bool save_checkpoint(const Config& c, const ct::WalkField& field, const Progress& p) {
  const json meta = {{"config", config_json(c)},
                     {"previous_probe", entries_json(p.previous_probe)},
                     {"history", p.history},
                     {"converged", p.converged},
                     {"table", entries_json(std::vector(p.table.begin(),
                                                        p.table.begin() + static_cast<std::ptrdiff_t>(p.table_done)))}};
  const std::string m = meta.dump();
  std::string bytes = kCheckpointMagic + std::to_string(m.size()) + "\n" + m + field.serialize();
  if (auto s = inkshape::util::write_file_atomic(c.checkpoint, bytes); !s) {
    std::fprintf(stderr, "inkshape-cusp-table: checkpoint not saved: %s\n", s.error().message.c_str());
    return false;
  }
  return true;
}

// Loads a checkpoint of the same configuration: false when there is none, an error when it exists
// but does not fit.
inkshape::Expected<bool> load_checkpoint(const Config& c, ct::WalkField& field, Progress& p) {
  if (!std::filesystem::exists(c.checkpoint)) return false;
  auto read = inkshape::util::read_text_file(c.checkpoint);
  if (!read) return read.error();
  const std::string& bytes = *read;
  const std::string magic = kCheckpointMagic;
  if (bytes.compare(0, magic.size(), magic) != 0)
    return inkshape::make_error(c.checkpoint + ": not a checkpoint of this tool");
  const std::size_t nl = bytes.find('\n', magic.size());
  if (nl == std::string::npos) return inkshape::make_error(c.checkpoint + ": truncated");
  const std::size_t len = std::stoul(bytes.substr(magic.size(), nl - magic.size()));
  json meta;
  try {
    meta = json::parse(bytes.substr(nl + 1, len));
  } catch (const std::exception& e) {
    return inkshape::make_error(c.checkpoint + ": " + e.what());
  }
  if (meta["config"] != config_json(c))
    return inkshape::make_error(c.checkpoint + ": made with other parameters (delete it or run without --resume)");
  if (!field.restore(bytes.substr(nl + 1 + len)))
    return inkshape::make_error(c.checkpoint + ": walk counts do not fit the grid");
  p.previous_probe = entries_of(meta["previous_probe"]);
  p.history = meta["history"];
  p.converged = meta["converged"].get<bool>();
  const auto done = entries_of(meta["table"]);
  std::copy(done.begin(), done.end(), p.table.begin());
  p.table_done = done.size();
  return true;
}

// Runs `cell(i)` for i in [0, n) on the configured threads; `tick` reports progress now and then.
template <class Cell, class Tick>
void parallel_cells(int threads, std::size_t first, std::size_t n, Cell cell, Tick tick) {
  std::atomic<std::size_t> next{first}, done{first};
  std::mutex m;
  auto work = [&] {
    for (std::size_t i; (i = next++) < n;) {
      cell(i);
      const std::size_t d = ++done;
      std::lock_guard lock(m);
      tick(d);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
}

std::size_t table_size(const Config& c) {
  return c.scales.size() * static_cast<std::size_t>(c.alpha_bins) * static_cast<std::size_t>(c.phi_bins);
}

// The table's cell i: (scale, alpha, phi) in the table's order.
core::HiddenCuspEntry compute_cell(const ct::WalkField& f, std::size_t i, int alpha_bins, int phi_bins,
                                   const std::vector<double>& scales, const ct::MeetingSearchOptions& search) {
  const std::size_t per_scale = static_cast<std::size_t>(alpha_bins) * static_cast<std::size_t>(phi_bins);
  const std::size_t s = i / per_scale, a = (i % per_scale) / static_cast<std::size_t>(phi_bins),
                    q = i % static_cast<std::size_t>(phi_bins);
  return ct::find_hidden_cusp(f, kTwoPi * static_cast<double>(a) / alpha_bins,
                              kTwoPi * static_cast<double>(q) / phi_bins, scales[s], search);
}

// Mean and 95th percentile of the hidden cusp's move (normalized units) and of its turn (radians).
json compare(const std::vector<core::HiddenCuspEntry>& a, const std::vector<core::HiddenCuspEntry>& b) {
  std::vector<double> moved, turned;
  for (std::size_t i = 0; i < a.size(); ++i) {
    moved.push_back(std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
    turned.push_back(std::abs(std::remainder(static_cast<double>(a[i].theta - b[i].theta), kTwoPi)));
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  auto quantile = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  return {{"median_move", quantile(moved, 0.5)},
          {"mean_move", mean(moved)},
          {"p95_move", quantile(moved, 0.95)},
          {"median_turn", quantile(turned, 0.5)},
          {"p95_turn", quantile(turned, 0.95)}};
}

/// Walks: doubles the count until the probe cells' hidden cusps stop moving (or the budget ends),
/// checkpointing after each batch.
void converge_walks(const Config& c, ct::WalkField& field, Progress& p) {
  const int probe = c.probe;
  const std::size_t probe_cells = c.scales.size() * static_cast<std::size_t>(probe) * static_cast<std::size_t>(probe);
  while (!p.converged && field.walks() < c.max_walks) {
    const unsigned long long batch =
        field.walks() == 0 ? c.min_walks : std::min<unsigned long long>(field.walks(), c.max_walks - field.walks());
    const auto t0 = Clock::now();
    std::fprintf(stderr, "simulating %llu walks (%llu so far) on %d threads...\n", batch,
                 static_cast<unsigned long long>(field.walks()), c.threads);
    field.simulate(batch, field.walks() + 1,
                   c.threads);  // the batch's seed is where it starts: resumable, reproducible
    field.prepare();
    std::vector<core::HiddenCuspEntry> probe_now(probe_cells);
    parallel_cells(
        c.threads, 0, probe_cells,
        [&](std::size_t i) { probe_now[i] = compute_cell(field, i, probe, probe, c.scales, c.search); },
        [](std::size_t) {});
    json entry = {{"walks", field.walks()}, {"seconds", seconds_since(t0)}};
    if (!p.previous_probe.empty()) {
      entry["change"] = compare(probe_now, p.previous_probe);
      // The 95th percentile, not the mean or the maximum: a few cells have two nearly equal maxima
      // and flip between them whatever the walk count.
      p.converged = entry["change"]["p95_move"].get<double>() < c.tolerance && field.walks() >= c.min_walks;
    }
    std::fprintf(stderr, "  %llu walks: %s\n", static_cast<unsigned long long>(field.walks()), entry.dump().c_str());
    p.history.push_back(entry);
    p.previous_probe = std::move(probe_now);
    save_checkpoint(c, field, p);
  }
  if (!p.converged)
    std::fprintf(stderr, "warning: not converged to %.3g within %llu walks; the table uses them all\n", c.tolerance,
                 c.max_walks);
}

/// The table's cells, with progress, checkpointed at most once a minute (a checkpoint carries the
/// whole walk field).
void compute_table(const Config& c, const ct::WalkField& field, Progress& p) {
  const std::size_t n = p.table.size();
  const auto t_table = Clock::now();
  const std::size_t resumed_at = p.table_done;
  auto last_saved = Clock::now();
  // Cells finish out of order across threads: compute in chunks so a checkpoint holds a prefix.
  const std::size_t chunk = std::max<std::size_t>(1, n / 20);
  for (std::size_t begin = p.table_done; begin < n; begin += chunk) {
    const std::size_t end = std::min(n, begin + chunk);
    parallel_cells(
        c.threads, begin, end,
        [&](std::size_t i) { p.table[i] = compute_cell(field, i, c.alpha_bins, c.phi_bins, c.scales, c.search); },
        [](std::size_t) {});
    p.table_done = end;
    const double el = seconds_since(t_table);
    const double rate = static_cast<double>(end - resumed_at) / std::max(el, 1e-9);
    std::fprintf(stderr, "table: %zu/%zu cells (%.0f%%), %.0f s, about %.0f s left\n", end, n,
                 100.0 * static_cast<double>(end) / static_cast<double>(n), el, static_cast<double>(n - end) / rate);
    if (end < n && seconds_since(last_saved) > 60) {
      save_checkpoint(c, field, p);
      last_saved = Clock::now();
    }
  }
}

/// The table file, with the convergence history as comments.
inkshape::Expected<void> write_table(const Config& c, const ct::WalkField& field, const Progress& p) {
  const core::HiddenCuspTable table(c.model, c.alpha_bins, c.phi_bins, c.scales, p.table, field.walks());
  std::string text = "// convergence (hidden cusp move between successive doublings of the walks, normalized units):\n";
  for (const auto& h : p.history) text += "//   " + h.dump() + "\n";
  text += table.to_text();
  return inkshape::util::write_file_atomic(c.output, text);
}

int run(const Config& c) {
  ct::WalkField field(c.model, c.grid);
  Progress p;
  p.table.resize(table_size(c));
  if (c.resume) {
    const auto loaded = load_checkpoint(c, field, p);
    if (!loaded) {
      std::fprintf(stderr, "inkshape-cusp-table: %s\n", loaded.error().message.c_str());
      return 1;
    }
    if (*loaded)
      std::fprintf(stderr, "resuming from %s: %llu walks, %zu/%zu table cells\n", c.checkpoint.c_str(),
                   static_cast<unsigned long long>(field.walks()), p.table_done, p.table.size());
  }
  const auto start = Clock::now();
  converge_walks(c, field, p);
  if (field.walks() > 0) field.prepare();
  compute_table(c, field, p);
  if (auto s = write_table(c, field, p); !s) {
    std::fprintf(stderr, "inkshape-cusp-table: %s (the checkpoint %s is kept)\n", s.error().message.c_str(),
                 c.checkpoint.c_str());
    return 1;
  }
  std::error_code ec;
  std::filesystem::remove(c.checkpoint, ec);
  std::fprintf(stderr, "wrote %s: %zu cells from %llu walks in %.0f s\n", c.output.c_str(), p.table.size(),
               static_cast<unsigned long long>(field.walks()), seconds_since(start));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Config c;
  CLI::App app{
      "inkshape-cusp-table: computes the hidden-cusp table for tee/cusp completions (seed §3.4.3) from directional "
      "random walks; "
      "shows progress, checkpoints, and resumes with --resume"};
  app.add_option("-o,--output", c.output,
                 "table to write (the repository's is core/completion/data/hidden_cusp_table.inc)")
      ->required();
  app.add_option("--checkpoint", c.checkpoint, "checkpoint file (default: OUTPUT.checkpoint)");
  app.add_flag("--resume", c.resume, "continue from the checkpoint if there is one");
  app.add_option("--step-px", c.model.step_px, "canvas pixels per walk step")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--sigma", c.model.sigma, "deviation of the heading change per step, radians")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--mean-steps", c.model.mean_steps, "mean walk length in steps")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--alpha-bins", c.alpha_bins, "cusp positions on the unit circle")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  app.add_option("--phi-bins", c.phi_bins, "cusp headings")->capture_default_str()->check(CLI::Range(1, 4096));
  app.add_option("--scales", c.scales, "pair distances in walk steps, ascending")
      ->capture_default_str()
      ->delimiter(',');
  app.add_option("--min-walks", c.min_walks, "walks of the first batch (and the least the table uses)")
      ->capture_default_str();
  app.add_option("--max-walks", c.max_walks, "walk budget")->capture_default_str();
  app.add_option("--tolerance", c.tolerance,
                 "converged when the 95th percentile of the move of the probe cells' hidden cusps between doublings is "
                 "below this (normalized units)")
      ->capture_default_str();
  app.add_option("--probe", c.probe, "probe cells per axis for the convergence check")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  app.add_option("--threads", c.threads, "threads")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--min-distance", c.search.min_distance,
                 "the hidden cusp keeps this far (normalized) from the tee and the cusp")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--branch-margin", c.search.branch_margin,
                 "clearance (normalized) of the hidden piece on the cusp's branch side (Rule 2)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
  std::vector<int> grid;
  app.add_option("--grid", grid, "walk field box: X_MIN X_MAX Y_MAX THETA_BINS (steps)")->expected(4);
  app.add_option(
         "--side-steps", c.grid.side_steps,
         "a walk's side (the side of a cusp its hidden branch lies on) is its lateral offset this many steps out")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  CLI11_PARSE(app, argc, argv);
  if (!grid.empty()) {
    c.grid.x_min = grid[0];
    c.grid.x_max = grid[1];
    c.grid.y_max = grid[2];
    c.grid.theta_bins = grid[3];
  }
  if (c.grid.x_min >= 0 || c.grid.x_max <= 0 || c.grid.y_max <= 0 || c.grid.theta_bins < 4) {
    std::fprintf(stderr, "inkshape-cusp-table: --grid needs X_MIN < 0 < X_MAX, Y_MAX > 0, THETA_BINS >= 4\n");
    return 1;
  }
  if (c.scales.empty() || !std::is_sorted(c.scales.begin(), c.scales.end()) || c.scales.front() <= 0) {
    std::fprintf(stderr, "inkshape-cusp-table: --scales must be positive and ascending\n");
    return 1;
  }
  if (c.min_walks == 0 || c.max_walks < c.min_walks) {
    std::fprintf(stderr, "inkshape-cusp-table: need 0 < --min-walks <= --max-walks\n");
    return 1;
  }
  if (c.checkpoint.empty()) c.checkpoint = c.output + ".checkpoint";
  return run(c);
}
