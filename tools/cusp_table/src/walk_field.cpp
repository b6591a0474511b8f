#include "inkshape/cusp_table/walk_field.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <thread>

namespace inkshape::cusp_table {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr char kMagic[8] = {'I', 'K', 'W', 'A', 'L', 'K', '0', '2'};

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

}  // namespace

WalkField::WalkField(core::RandomWalkModel model, WalkFieldGrid grid)
    : model_(model),
      grid_(grid),
      nx_(grid.x_max - grid.x_min + 1),
      ny_(2 * grid.y_max + 1),
      counts_(static_cast<std::size_t>(nx_) * ny_ * grid.theta_bins, 0u),
      sided_counts_(counts_.size(), 0u) {}

std::size_t WalkField::index(int ix, int iy, int it) const {
  return (static_cast<std::size_t>(ix) * ny_ + static_cast<std::size_t>(iy)) * grid_.theta_bins +
         static_cast<std::size_t>(it);
}

namespace {

/// Runs `run(t, n)` on `threads` threads, the `walks` shared out as evenly as they go.
template <class Run>
void split_over_threads(int threads, std::uint64_t walks, Run run) {
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    const std::uint64_t n = walks / threads + (static_cast<std::uint64_t>(t) < walks % threads ? 1 : 0);
    pool.emplace_back(run, t, n);
  }
  for (auto& th : pool) th.join();
}

void add_counts(std::vector<std::uint32_t>& total, const std::vector<std::uint32_t>& part) {
  for (std::size_t i = 0; i < total.size(); ++i) total[i] += part[i];
}

}  // namespace

// seed §3.4.3: C¹ walks, the heading turning by a Gaussian each step, lengths exponential.
void WalkField::simulate(std::uint64_t walks, std::uint64_t seed, int threads) {
  threads = std::max(1, threads);
  struct Partial {
    std::vector<std::uint32_t> all, sided;
  };
  std::vector<Partial> partial(static_cast<std::size_t>(threads));
  const double bin = grid_.theta_bins / kTwoPi;
  const double stop = 1.0 - std::exp(-1.0 / model_.mean_steps);  // geometric hazard per step
  const std::size_t side_steps = static_cast<std::size_t>(std::max(1, grid_.side_steps));
  auto run = [&](int t, std::uint64_t n) {
    Partial& c = partial[static_cast<std::size_t>(t)];
    c.all.assign(counts_.size(), 0u);
    c.sided.assign(counts_.size(), 0u);
    std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(t));
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, model_.sigma);
    const double log_keep = std::log1p(-stop);
    // The cell of a state, or none outside the box.
    auto cell = [&](double x, double y, double theta) -> std::optional<std::size_t> {
      const int ix = static_cast<int>(std::lround(x)) - grid_.x_min;
      const int iy = static_cast<int>(std::lround(y)) + grid_.y_max;
      if (ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) return std::nullopt;
      const int it = static_cast<int>(std::lround(wrap(theta) * bin)) % grid_.theta_bins;
      return index(ix, iy, it);
    };
    struct State {
      double x, y, theta;
    };
    std::vector<State> opening;  // the states before the walk's side is known
    double side = 0;
    auto count = [&](const State& s) {
      const auto direct = cell(s.x, s.y, s.theta), mirrored = cell(s.x, -s.y, -s.theta);
      if (direct) ++c.all[*direct];
      if (mirrored) ++c.all[*mirrored];
      if (const auto& sided = side > 0 ? direct : mirrored) ++c.sided[*sided];
      return direct.has_value();
    };
    auto settle_side = [&](double y) {
      side = y >= 0 ? 1.0 : -1.0;
      for (const State& s : opening) count(s);
      opening.clear();
    };
    for (std::uint64_t w = 0; w < n; ++w) {
      // Geometric length >= 1 (the number of steps before the walk stops).
      const auto steps = 1 + static_cast<std::uint64_t>(std::floor(std::log1p(-uniform(rng)) / log_keep));
      double x = 0, y = 0, theta = 0;
      side = 0;
      for (std::uint64_t s = 0; s < steps; ++s) {
        x += std::cos(theta);
        y += std::sin(theta);
        bool inside = true;
        if (side == 0) {
          opening.push_back({x, y, theta});
          if (opening.size() == side_steps) settle_side(y);
        } else {
          inside = count({x, y, theta});
        }
        if (!inside) {  // stop simulating a walk that cannot come back into the box before it ends
          const double out = std::max({grid_.x_min - x, x - grid_.x_max, std::abs(y) - grid_.y_max});
          if (out > static_cast<double>(steps - s)) break;
        }
        theta += normal(rng);
      }
      if (side == 0) settle_side(y);  // shorter than side_steps: its end decides
    }
  };
  split_over_threads(threads, walks, run);
  for (const auto& c : partial) {
    add_counts(counts_, c.all);
    add_counts(sided_counts_, c.sided);
  }
  walks_ += walks;
  smooth_.clear();
  sided_smooth_.clear();
}

void WalkField::prepare() {
  smooth_ = smoothed_log(counts_);
  sided_smooth_ = smoothed_log(sided_counts_);
}

std::vector<float> WalkField::smoothed_log(const std::vector<std::uint32_t>& counts) const {
  // Separable Gaussian, sigma = 1 cell, radius 3; theta wraps around.
  const float k[7] = {0.00443f, 0.05400f, 0.24197f, 0.39894f, 0.24197f, 0.05400f, 0.00443f};
  const int nt = grid_.theta_bins;
  // One pass along one axis: theta wraps around, x and y end at the box.
  const auto pass = [&](const std::vector<float>& from, std::vector<float>& to, int axis) {
    const int size[3] = {nx_, ny_, nt};
    for (int ix = 0; ix < nx_; ++ix)
      for (int iy = 0; iy < ny_; ++iy)
        for (int it = 0; it < nt; ++it) {
          float s = 0;
          for (int d = -3; d <= 3; ++d) {
            int at[3] = {ix, iy, it};
            at[axis] += d;
            if (axis == 2)
              at[2] = (at[2] + nt) % nt;
            else if (at[axis] < 0 || at[axis] >= size[axis])
              continue;
            s += k[d + 3] * from[index(at[0], at[1], at[2])];
          }
          to[index(ix, iy, it)] = s;
        }
  };
  std::vector<float> a(counts.begin(), counts.end()), b(a.size());
  pass(a, b, 2);
  pass(b, a, 1);
  pass(a, b, 0);
  // Lookups interpolate the log (the product of densities is a sum there); a floor far below one
  // count keeps unvisited cells finite but hopeless.
  for (float& v : b) v = std::log(v + 1e-6f);
  return b;
}

double WalkField::log_density(double x, double y, double theta, WalkSet set) const {
  const std::vector<float>& smooth = set == WalkSet::all ? smooth_ : sided_smooth_;
  if (smooth.empty()) throw std::logic_error("WalkField::log_density before prepare()");
  const double fx = x - grid_.x_min, fy = y + grid_.y_max;
  if (!(fx >= 0 && fx < nx_ - 1 && fy >= 0 && fy < ny_ - 1)) return -std::numeric_limits<double>::infinity();
  const int nt = grid_.theta_bins;
  double ft = theta * (nt / kTwoPi);
  ft -= nt * std::floor(ft / nt);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy), it = std::min(static_cast<int>(ft), nt - 1);
  const double tx = fx - ix, ty = fy - iy, tt = ft - it;
  double v = 0;
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy)
      for (int dt = 0; dt < 2; ++dt)
        v += (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dt ? tt : 1 - tt) *
             smooth[index(ix + dx, iy + dy, (it + dt) % nt)];
  return v;
}

std::string WalkField::serialize() const {
  std::string out(kMagic, sizeof kMagic);
  auto put = [&](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  put(&model_, sizeof model_);
  put(&grid_, sizeof grid_);
  put(&walks_, sizeof walks_);
  put(counts_.data(), counts_.size() * sizeof(std::uint32_t));
  put(sided_counts_.data(), sided_counts_.size() * sizeof(std::uint32_t));
  return out;
}

bool WalkField::restore(const std::string& bytes) {
  const std::size_t need =
      sizeof kMagic + sizeof model_ + sizeof grid_ + sizeof walks_ + 2 * counts_.size() * sizeof(std::uint32_t);
  if (bytes.size() != need || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return false;
  const char* p = bytes.data() + sizeof kMagic;
  core::RandomWalkModel m;
  WalkFieldGrid g;
  std::memcpy(&m, p, sizeof m);
  std::memcpy(&g, p + sizeof m, sizeof g);
  if (!(m == model_) || !(g == grid_)) return false;
  p += sizeof m + sizeof g;
  std::memcpy(&walks_, p, sizeof walks_);
  const std::size_t bytes_per_histogram = counts_.size() * sizeof(std::uint32_t);
  std::memcpy(counts_.data(), p + sizeof walks_, bytes_per_histogram);
  std::memcpy(sided_counts_.data(), p + sizeof walks_ + bytes_per_histogram, bytes_per_histogram);
  smooth_.clear();
  sided_smooth_.clear();
  return true;
}

}  // namespace inkshape::cusp_table
