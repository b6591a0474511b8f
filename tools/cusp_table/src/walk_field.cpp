#include "inkshape/cusp_table/walk_field.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <algorithm>
#include <thread>

namespace inkshape::cusp_table {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr char kMagic[8] = {'I', 'K', 'W', 'A', 'L', 'K', '0', '1'};

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

}  // namespace

WalkField::WalkField(core::RandomWalkModel model, WalkFieldGrid grid)
    : model_(model), grid_(grid), nx_(grid.x_max - grid.x_min + 1), ny_(2 * grid.y_max + 1),
      counts_(static_cast<std::size_t>(nx_) * ny_ * grid.theta_bins, 0u) {}

std::size_t WalkField::index(int ix, int iy, int it) const {
  return (static_cast<std::size_t>(ix) * ny_ + static_cast<std::size_t>(iy)) * grid_.theta_bins + static_cast<std::size_t>(it);
}

// seed §3.4.3: C¹ walks, the heading turning by a Gaussian each step, lengths exponential.
void WalkField::simulate(std::uint64_t walks, std::uint64_t seed, int threads) {
  threads = std::max(1, threads);
  std::vector<std::vector<std::uint32_t>> partial(static_cast<std::size_t>(threads));
  const double bin = grid_.theta_bins / kTwoPi;
  const double stop = 1.0 - std::exp(-1.0 / model_.mean_steps);  // geometric hazard per step
  auto run = [&](int t, std::uint64_t n) {
    std::vector<std::uint32_t>& c = partial[static_cast<std::size_t>(t)];
    c.assign(counts_.size(), 0u);
    std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(t));
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, model_.sigma);
    const double log_keep = std::log1p(-stop);
    auto count = [&](double x, double y, double theta) {
      const int ix = static_cast<int>(std::lround(x)) - grid_.x_min;
      const int iy = static_cast<int>(std::lround(y)) + grid_.y_max;
      if (ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) return false;
      const int it = static_cast<int>(std::lround(wrap(theta) * bin)) % grid_.theta_bins;
      ++c[index(ix, iy, it)];
      return true;
    };
    for (std::uint64_t w = 0; w < n; ++w) {
      // Geometric length >= 1 (the number of steps before the walk stops).
      const auto steps = 1 + static_cast<std::uint64_t>(std::floor(std::log1p(-uniform(rng)) / log_keep));
      double x = 0, y = 0, theta = 0;
      for (std::uint64_t s = 0; s < steps; ++s) {
        x += std::cos(theta);
        y += std::sin(theta);
        const bool inside = count(x, y, theta);
        count(x, -y, -theta);
        if (!inside) {  // stop simulating a walk that cannot come back into the box before it ends
          const double out = std::max({grid_.x_min - x, x - grid_.x_max, std::abs(y) - grid_.y_max});
          if (out > static_cast<double>(steps - s)) break;
        }
        theta += normal(rng);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    const std::uint64_t n = walks / threads + (static_cast<std::uint64_t>(t) < walks % threads ? 1 : 0);
    pool.emplace_back(run, t, n);
  }
  for (auto& th : pool) th.join();
  for (const auto& c : partial)
    for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += c[i];
  walks_ += walks;
  smooth_.clear();
}

void WalkField::prepare() {
  // Separable Gaussian, sigma = 1 cell, radius 3; theta wraps around.
  const float k[7] = {0.00443f, 0.05400f, 0.24197f, 0.39894f, 0.24197f, 0.05400f, 0.00443f};
  const int nt = grid_.theta_bins;
  std::vector<float> a(counts_.begin(), counts_.end()), b(a.size());
  for (int ix = 0; ix < nx_; ++ix)
    for (int iy = 0; iy < ny_; ++iy)
      for (int it = 0; it < nt; ++it) {
        float s = 0;
        for (int d = -3; d <= 3; ++d) s += k[d + 3] * a[index(ix, iy, (it + d + nt) % nt)];
        b[index(ix, iy, it)] = s;
      }
  for (int ix = 0; ix < nx_; ++ix)
    for (int iy = 0; iy < ny_; ++iy)
      for (int it = 0; it < nt; ++it) {
        float s = 0;
        for (int d = -3; d <= 3; ++d)
          if (iy + d >= 0 && iy + d < ny_) s += k[d + 3] * b[index(ix, iy + d, it)];
        a[index(ix, iy, it)] = s;
      }
  for (int ix = 0; ix < nx_; ++ix)
    for (int iy = 0; iy < ny_; ++iy)
      for (int it = 0; it < nt; ++it) {
        float s = 0;
        for (int d = -3; d <= 3; ++d)
          if (ix + d >= 0 && ix + d < nx_) s += k[d + 3] * a[index(ix + d, iy, it)];
        b[index(ix, iy, it)] = s;
      }
  // Lookups interpolate the log (the product of densities is a sum there); a floor far below one
  // count keeps unvisited cells finite but hopeless.
  for (float& v : b) v = std::log(v + 1e-6f);
  smooth_ = std::move(b);
}

double WalkField::log_density(double x, double y, double theta) const {
  if (smooth_.empty()) throw std::logic_error("WalkField::log_density before prepare()");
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
        v += (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dt ? tt : 1 - tt) * smooth_[index(ix + dx, iy + dy, (it + dt) % nt)];
  return v;
}

std::string WalkField::serialize() const {
  std::string out(kMagic, sizeof kMagic);
  auto put = [&](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  put(&model_, sizeof model_);
  put(&grid_, sizeof grid_);
  put(&walks_, sizeof walks_);
  put(counts_.data(), counts_.size() * sizeof(std::uint32_t));
  return out;
}

bool WalkField::restore(const std::string& bytes) {
  const std::size_t need = sizeof kMagic + sizeof model_ + sizeof grid_ + sizeof walks_ + counts_.size() * sizeof(std::uint32_t);
  if (bytes.size() != need || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) return false;
  const char* p = bytes.data() + sizeof kMagic;
  core::RandomWalkModel m;
  WalkFieldGrid g;
  std::memcpy(&m, p, sizeof m);
  std::memcpy(&g, p + sizeof m, sizeof g);
  if (!(m == model_) || !(g == grid_)) return false;
  p += sizeof m + sizeof g;
  std::memcpy(&walks_, p, sizeof walks_);
  std::memcpy(counts_.data(), p + sizeof walks_, counts_.size() * sizeof(std::uint32_t));
  smooth_.clear();
  return true;
}

}  // namespace inkshape::cusp_table
