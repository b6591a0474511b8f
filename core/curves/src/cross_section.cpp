#include "inkshape/core/curves/cross_section.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

/// The outline's polar angle at each point, unwrapped, turning counter-clockwise (b1 toward b2).
std::vector<double> unwrapped_angles(std::vector<Eigen::Vector2d>& closed) {
  std::vector<double> phi{std::atan2(closed[0].y(), closed[0].x())};
  for (std::size_t i = 1; i < closed.size(); ++i)
    phi.push_back(phi.back() + std::remainder(std::atan2(closed[i].y(), closed[i].x()) - phi.back(), 2 * M_PI));
  if (phi.back() < phi.front()) {  // drawn clockwise: the same outline the other way round
    std::reverse(closed.begin(), closed.end());
    std::reverse(phi.begin(), phi.end());
  }
  return phi;
}

/// The outline as a hand draws it made one turn around the curve (docs/curves.md §5): a stroke that
/// runs on past its start is cut at its last point short of a whole turn; either way the chord back
/// to its start closes it.
std::vector<Eigen::Vector2d> one_turn(const std::vector<Eigen::Vector2d>& outline) {
  std::vector<Eigen::Vector2d> out{outline.front()};
  double phi = std::atan2(outline[0].y(), outline[0].x()), turned = 0;
  for (std::size_t i = 1; i < outline.size(); ++i) {
    const double step = std::remainder(std::atan2(outline[i].y(), outline[i].x()) - phi, 2 * M_PI);
    if (std::abs(turned + step) >= 2 * M_PI) break;  // this point is past the start: close from the last
    turned += step, phi += step;
    out.push_back(outline[i]);
  }
  if ((out.back() - out.front()).norm() > 1e-12) out.push_back(out.front());
  return out;
}

/// Drops the points at which a hand's jitter turns the outline back by less than `tolerance`
/// (radians), so that a star-shaped outline drawn by hand is read as one; a larger fold stays.
void drop_jitter(std::vector<Eigen::Vector2d>& closed, std::vector<double>& phi, double tolerance) {
  std::vector<Eigen::Vector2d> p{closed.front()};
  std::vector<double> a{phi.front()};
  for (std::size_t i = 1; i < phi.size(); ++i) {
    if (phi[i] < a.back() && phi[i] > a.back() - tolerance && i + 1 < phi.size()) continue;
    p.push_back(closed[i]);
    a.push_back(phi[i]);
  }
  closed.swap(p);
  phi.swap(a);
}

std::string degrees(double angle) {
  return std::to_string(static_cast<int>(std::lround(std::fmod(angle * 180 / M_PI + 720, 360)))) + " degrees";
}

}  // namespace

// seed §5.1.3: r(theta) of a star-shaped outline.
CrossSection star_section(const std::vector<Eigen::Vector2d>& outline, int samples) {
  if (outline.size() < 3) throw InvalidInput("a cross-section needs at least 3 points");
  for (const Eigen::Vector2d& p : outline)
    if (p.norm() < 1e-9) throw InvalidInput("the cross-section passes through the curve: it must go around it");
  std::vector<Eigen::Vector2d> closed = one_turn(outline);
  std::vector<double> phi = unwrapped_angles(closed);
  drop_jitter(closed, phi, 3 * M_PI / 180);
  const double turn = phi.back() - phi.front();
  if (std::abs(turn - 2 * M_PI) > 1e-6)
    throw InvalidInput("the cross-section goes around the curve " + std::to_string(std::lround(turn / (2 * M_PI))) +
                       " times: it must go around it once");
  for (std::size_t i = 1; i < phi.size(); ++i)
    if (phi[i] < phi[i - 1])
      throw InvalidInput("the cross-section is not star-shaped: the ray at " + degrees(phi[i]) +
                         " from the curve meets it more than once");
  CrossSection out;
  for (int k = 0; k < samples; ++k) {
    // The sample's angle, in the unwrapped range [phi0, phi0 + 2 pi).
    const double theta = phi.front() + std::fmod(2 * M_PI * k / samples - phi.front() + 8 * M_PI, 2 * M_PI);
    std::size_t seg = 0;
    while (seg + 2 < phi.size() && phi[seg + 1] < theta) ++seg;
    const Eigen::Vector2d a = closed[seg], b = closed[seg + 1];
    const Eigen::Vector2d dir(std::cos(theta), std::sin(theta));
    // The ray r * dir meets segment a + s (b - a): r dir + s (a - b) = a, by Cramer's rule.
    const Eigen::Vector2d e = a - b;
    out.radius.push_back((a.x() * e.y() - a.y() * e.x()) / (dir.x() * e.y() - dir.y() * e.x()));
  }
  return out;
}

CrossSection circle_section(double radius, int samples) {
  return {std::vector<double>(static_cast<std::size_t>(samples), radius)};
}

CrossSection interpolate_sections(const CrossSection& a, const CrossSection& b, double u) {
  if (a.radius.size() != b.radius.size()) throw InvalidInput("cross-sections of different sample counts");
  CrossSection out;
  for (std::size_t k = 0; k < a.radius.size(); ++k) out.radius.push_back((1 - u) * a.radius[k] + u * b.radius[k]);
  return out;
}

// seed §5.1.3.
std::vector<CrossSection> sections_along(const std::vector<SectionKey>& keys, const std::vector<double>& fractions,
                                         const SectionSpread& spread) {
  if (keys.empty()) throw InvalidInput("a generalized cylinder needs a cross-section");
  std::vector<SectionKey> sorted = keys;
  std::sort(sorted.begin(), sorted.end(), [](const SectionKey& a, const SectionKey& b) { return a.at < b.at; });
  std::vector<CrossSection> out;
  for (double f : fractions) {
    if (sorted.size() == 1) {
      const double scale = spread.start_scale + f * (spread.end_scale - spread.start_scale);
      out.push_back(interpolate_sections(sorted[0].section, sorted[0].section, 0));
      for (double& r : out.back().radius) r *= scale;
      continue;
    }
    std::size_t k = 0;
    while (k + 2 < sorted.size() && sorted[k + 1].at <= f) ++k;
    const double span = sorted[k + 1].at - sorted[k].at;
    const double u = span > 0 ? std::clamp((f - sorted[k].at) / span, 0.0, 1.0) : 0.0;
    out.push_back(interpolate_sections(sorted[k].section, sorted[k + 1].section, u));
  }
  return out;
}

}  // namespace inkshape::core
