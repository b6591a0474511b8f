#include "inkshape/core/completion/hidden_cusp_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kFormatVersion = 2;  // 2: entries for hidden branches on the cusp's +y side

// The numbers of the text format, // comments skipped, separated by commas and white space.
std::vector<double> numbers_of(std::string_view text) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == ',' || c == ' ' || c == '\n' || c == '\r' || c == '\t') {
      ++i;
    } else {
      double v = 0;
      const auto r = std::from_chars(text.data() + i, text.data() + text.size(), v);
      if (r.ec != std::errc()) throw InvalidInput("hidden-cusp table: not a number at offset " + std::to_string(i));
      out.push_back(v);
      i = static_cast<std::size_t>(r.ptr - text.data());
    }
  }
  return out;
}

HiddenCuspTable from_numbers(const double* v, std::size_t n) {
  constexpr std::size_t kHeader = 8;
  if (n < kHeader) throw InvalidInput("hidden-cusp table: truncated header");
  if (static_cast<int>(v[0]) != kFormatVersion)
    throw InvalidInput("hidden-cusp table: format " + std::to_string(static_cast<int>(v[0])) + ", this build reads " +
                       std::to_string(kFormatVersion));
  const int alpha_bins = static_cast<int>(v[1]), phi_bins = static_cast<int>(v[2]), scales = static_cast<int>(v[3]);
  if (alpha_bins < 1 || phi_bins < 1 || scales < 1 || alpha_bins > 4096 || phi_bins > 4096 || scales > 64)
    throw InvalidInput("hidden-cusp table: bad dimensions");
  const RandomWalkModel model{v[4], v[5], v[6]};
  const auto walks = static_cast<unsigned long long>(v[7]);
  const std::size_t cells = static_cast<std::size_t>(alpha_bins) * phi_bins * scales;
  if (n != kHeader + scales + 4 * cells)
    throw InvalidInput("hidden-cusp table: " + std::to_string(n) + " numbers, the header promises " +
                       std::to_string(kHeader + scales + 4 * cells));
  std::vector<double> s(v + kHeader, v + kHeader + scales);
  std::vector<HiddenCuspEntry> e(cells);
  const double* d = v + kHeader + scales;
  for (std::size_t i = 0; i < cells; ++i)
    e[i] = {static_cast<float>(d[4 * i]), static_cast<float>(d[4 * i + 1]), static_cast<float>(d[4 * i + 2]),
            static_cast<float>(d[4 * i + 3])};
  return HiddenCuspTable(model, alpha_bins, phi_bins, std::move(s), std::move(e), walks);
}

const double kBundledTable[] = {
#include "hidden_cusp_table.inc"
};

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0 ? a + kTwoPi : a;
}

}  // namespace

HiddenCuspTable::HiddenCuspTable(RandomWalkModel model, int alpha_bins, int phi_bins, std::vector<double> scales_steps,
                                 std::vector<HiddenCuspEntry> entries, unsigned long long walks)
    : model_(model),
      alpha_bins_(alpha_bins),
      phi_bins_(phi_bins),
      scales_(std::move(scales_steps)),
      entries_(std::move(entries)),
      walks_(walks) {
  if (alpha_bins_ < 1 || phi_bins_ < 1 || scales_.empty() ||
      entries_.size() != scales_.size() * static_cast<std::size_t>(alpha_bins_) * phi_bins_)
    throw InvalidInput("hidden-cusp table: entries do not match its dimensions");
  if (!std::is_sorted(scales_.begin(), scales_.end()) || scales_.front() <= 0)
    throw InvalidInput("hidden-cusp table: scales must be positive and ascending");
}

HiddenCuspTable HiddenCuspTable::bundled() { return from_numbers(kBundledTable, std::size(kBundledTable)); }

HiddenCuspTable HiddenCuspTable::parse(std::string_view text) {
  const std::vector<double> v = numbers_of(text);
  return from_numbers(v.data(), v.size());
}

std::string HiddenCuspTable::to_text() const {
  std::string out;
  char line[160];
  out += "// inkshape hidden-cusp table (seed §3.4.3), written by inkshape-cusp-table; regenerate, do not edit.\n";
  out += "// version, alpha bins, phi bins, scales, step px, sigma, mean steps, walks; then the scales (pair\n";
  out += "// distance in steps); then per scale, alpha, phi: hidden cusp x, y, theta, log density, for a\n";
  out += "// hidden branch on the +y side of the cusp's heading (the other side is the mirror image).\n";
  std::snprintf(line, sizeof line, "%d, %d, %d, %zu, %.9g, %.9g, %.9g, %llu,\n", kFormatVersion, alpha_bins_, phi_bins_,
                scales_.size(), model_.step_px, model_.sigma, model_.mean_steps, walks_);
  out += line;
  for (double s : scales_) {
    std::snprintf(line, sizeof line, "%.9g, ", s);
    out += line;
  }
  out += "\n";
  for (const HiddenCuspEntry& e : entries_) {
    std::snprintf(line, sizeof line, "%.7g, %.7g, %.7g, %.7g,\n", static_cast<double>(e.x), static_cast<double>(e.y),
                  static_cast<double>(e.theta), static_cast<double>(e.log_p));
    out += line;
  }
  return out;
}

const HiddenCuspEntry& HiddenCuspTable::at(std::size_t scale, int a, int p) const {
  a = ((a % alpha_bins_) + alpha_bins_) % alpha_bins_;
  p = ((p % phi_bins_) + phi_bins_) % phi_bins_;
  return entries_[(scale * static_cast<std::size_t>(alpha_bins_) + static_cast<std::size_t>(a)) * phi_bins_ +
                  static_cast<std::size_t>(p)];
}

HiddenCuspEntry HiddenCuspTable::bilinear(std::size_t scale, double alpha, double phi) const {
  const double fa = wrap(alpha) / kTwoPi * alpha_bins_, fp = wrap(phi) / kTwoPi * phi_bins_;
  const int a0 = static_cast<int>(std::floor(fa)), p0 = static_cast<int>(std::floor(fp));
  const double ta = fa - a0, tp = fp - p0;
  double x = 0, y = 0, c = 0, s = 0, l = 0;
  for (int da = 0; da < 2; ++da)
    for (int dp = 0; dp < 2; ++dp) {
      const double w = (da ? ta : 1 - ta) * (dp ? tp : 1 - tp);
      const HiddenCuspEntry& e = at(scale, a0 + da, p0 + dp);
      x += w * e.x;
      y += w * e.y;
      c += w * std::cos(e.theta);  // headings interpolate as unit vectors, not as angles
      s += w * std::sin(e.theta);
      l += w * e.log_p;
    }
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(std::atan2(s, c)), static_cast<float>(l)};
}

HiddenCuspEntry HiddenCuspTable::normalized(double alpha, double phi, double scale_steps) const {
  if (entries_.empty()) throw InvalidOperation("hidden-cusp table is empty");
  const auto hi = std::upper_bound(scales_.begin(), scales_.end(), scale_steps);
  if (hi == scales_.begin()) return bilinear(0, alpha, phi);
  if (hi == scales_.end()) return bilinear(scales_.size() - 1, alpha, phi);
  const std::size_t i1 = static_cast<std::size_t>(hi - scales_.begin()), i0 = i1 - 1;
  const double t = std::log(scale_steps / scales_[i0]) / std::log(scales_[i1] / scales_[i0]);
  const HiddenCuspEntry a = bilinear(i0, alpha, phi), b = bilinear(i1, alpha, phi);
  const double c = (1 - t) * std::cos(a.theta) + t * std::cos(b.theta),
               s = (1 - t) * std::sin(a.theta) + t * std::sin(b.theta);
  return {static_cast<float>((1 - t) * a.x + t * b.x), static_cast<float>((1 - t) * a.y + t * b.y),
          static_cast<float>(std::atan2(s, c)), static_cast<float>((1 - t) * a.log_p + t * b.log_p)};
}

// seed §3.4.3: rotate and translate so the tee sits at the origin heading +x, scale so the cusp lies
// on the unit circle, look up, and map the hidden cusp back.
HiddenCusp HiddenCuspTable::locate(const Eigen::Vector2d& tee, const Eigen::Vector2d& tee_direction,
                                   const Eigen::Vector2d& cusp, const Eigen::Vector2d& cusp_direction,
                                   BranchSide side) const {
  // v is the user's right of u on the canvas (y down): the table's +y. A left branch is looked up in
  // the mirror image, whose frame has v flipped.
  const Eigen::Vector2d u = tee_direction.normalized();
  const Eigen::Vector2d v = (side == BranchSide::right ? 1.0 : -1.0) * Eigen::Vector2d(-u.y(), u.x());
  const Eigen::Vector2d rel = cusp - tee;
  const double distance = rel.norm();
  if (!(distance > 0)) throw InvalidInput("hidden cusp: the tee and the cusp coincide");
  const double alpha = std::atan2(rel.dot(v), rel.dot(u));
  const double phi = std::atan2(cusp_direction.dot(v), cusp_direction.dot(u));
  const HiddenCuspEntry e = normalized(alpha, phi, distance / model_.step_px);
  HiddenCusp h;
  h.position = tee + distance * (static_cast<double>(e.x) * u + static_cast<double>(e.y) * v);
  h.direction = std::cos(e.theta) * u + std::sin(e.theta) * v;
  return h;
}

}  // namespace inkshape::core
