#include "inkshape/core/contour/round_sections.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "inkshape/core/contour/energy_inflation.h"

#include "contour_fixtures.h"
#include "oracle_surfaces.h"

namespace inkshape::core {
namespace {

using namespace test_fixtures;
using namespace test_oracle;

/// The factors at the vertices where f is at least `depth` of its largest value (away from the
/// folds, where the Hessian is noisiest), as (least, greatest).
std::pair<double, double> factors_inside(const Paneled& p, double depth) {
  const InflationFields fields = inflation_fields(p.triangulation, p.paneling, 1.0);
  const std::vector<double> c = round_section_factors(p.triangulation, p.paneling, fields.f);
  const double top = *std::max_element(fields.f.begin(), fields.f.end());
  double lo = 1e9, hi = -1e9;
  for (std::size_t v = 0; v < c.size(); ++v)
    if (fields.f[v] >= depth * top) lo = std::min(lo, c[v]), hi = std::max(hi, c[v]);
  return {lo, hi};
}

// A disc's f = r^2 - |x|^2 has a Hessian of -2 I: a sphere, as sqrt(f) was.
TEST(RoundSections, ADiscKeepsItsHemisphere) {
  const auto [lo, hi] = factors_inside(paneled(labeled("circle")), 0.2);
  EXPECT_GT(lo, 0.9);
  EXPECT_LE(hi, 1.0);
}

// In a capsule's straight middle f = 2 (r^2 - y^2): one eigenvalue 0, so c = 1/2 and c f = r^2 - y^2,
// a round tube of the drawn width (sqrt(f) was sqrt(2) r deep).
TEST(RoundSections, ATubeIsRound) {
  const Paneled p = paneled(labeled(visible_contours({transformed(capsule(1.6, 0.45), Eigen::Matrix3d::Identity(), {0, 0, 0})}).sketch));
  const InflationFields fields = inflation_fields(p.triangulation, p.paneling, 1.0);
  const std::vector<double> c = round_section_factors(p.triangulation, p.paneling, fields.f);
  double centre_x = 0, n = 0, top = 0;
  for (std::size_t v = 0; v < c.size(); ++v) top = std::max(top, fields.f[v]);
  for (const auto& q : p.triangulation.points) centre_x += q.x(), ++n;
  centre_x /= n;
  int checked = 0;
  for (std::size_t v = 0; v < c.size(); ++v) {
    const Eigen::Vector2d& q = p.triangulation.points[static_cast<std::size_t>(p.paneling.point[v])];
    if (std::abs(q.x() - centre_x) > 60 || fields.f[v] < 0.3 * top) continue;
    EXPECT_NEAR(c[v], 0.5, 0.08) << "at " << q.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

// A round body over an ellipse with axes A, B: z^2 = B^2 (1 - x^2/A^2 - y^2/B^2), so c = (1 + B^2/A^2) / 2.
TEST(RoundSections, AnEllipseGetsTheRoundBodyOverIt) {
  const double a = 2.2, b = 0.7, expected = 0.5 * (1 + b * b / (a * a));
  const auto [lo, hi] = factors_inside(paneled(labeled(visible_contours({transformed(ellipsoid(a, b, b), Eigen::Matrix3d::Identity(), {0, 0, 0})}).sketch)), 0.3);
  EXPECT_NEAR(lo, expected, 0.06);
  EXPECT_NEAR(hi, expected, 0.06);
}

// Shape, not only the factor: the tube's depth at its middle is its drawn half-width.
TEST(RoundSections, TheTubeIsAsDeepAsItIsWide) {
  const Paneled p = paneled(labeled(visible_contours({transformed(capsule(1.6, 0.45), Eigen::Matrix3d::Identity(), {0, 0, 0})}).sketch));
  const InflationFields fields = inflation_fields(p.triangulation, p.paneling, 1.0);
  const std::vector<double> c = round_section_factors(p.triangulation, p.paneling, fields.f);
  double lo_y = 1e9, hi_y = -1e9, top = 0;
  for (const auto& q : p.triangulation.points) lo_y = std::min(lo_y, q.y()), hi_y = std::max(hi_y, q.y());
  for (std::size_t v = 0; v < c.size(); ++v) top = std::max(top, std::sqrt(c[v] * fields.f[v]));
  EXPECT_NEAR(top, 0.5 * (hi_y - lo_y), 0.04 * (hi_y - lo_y));
}

// The centre of a section: a tube's points, fold vertices included, all have it on the tube's middle
// line (its straight part: within 5 % of the width of it); a disc's, at its centre (within 10 % of
// the radius, away from the fold where the gradient is one-sided).
TEST(RoundSections, EverySectionIsCentredOnTheMiddleLine) {
  const Paneled tube = paneled(labeled(visible_contours({transformed(capsule(1.6, 0.45), Eigen::Matrix3d::Identity(), {0, 0, 0})}).sketch));
  const InflationFields tf = inflation_fields(tube.triangulation, tube.paneling, 1.0);
  const std::vector<Eigen::Vector2d> centres = section_centres(
      tube.triangulation, tube.paneling, tf.f, round_section_factors(tube.triangulation, tube.paneling, tf.f), 1.0);
  double lo_y = 1e9, hi_y = -1e9, mid_x = 0;
  for (const auto& q : tube.triangulation.points) lo_y = std::min(lo_y, q.y()), hi_y = std::max(hi_y, q.y()), mid_x += q.x();
  mid_x /= static_cast<double>(tube.triangulation.points.size());
  int checked = 0;
  for (std::size_t v = 0; v < centres.size(); ++v) {
    const Eigen::Vector2d& q = tube.triangulation.points[static_cast<std::size_t>(tube.paneling.point[v])];
    if (std::abs(q.x() - mid_x) > 60) continue;
    EXPECT_NEAR(centres[v].y(), 0.5 * (lo_y + hi_y), 0.05 * (hi_y - lo_y)) << "at " << q.transpose();
    EXPECT_NEAR(centres[v].x(), q.x(), 0.05 * (hi_y - lo_y));
    ++checked;
  }
  EXPECT_GT(checked, 40);
  const Paneled disc = paneled(labeled(visible_contours({transformed(ellipsoid(1.2, 1.2, 1.2), Eigen::Matrix3d::Identity(), {0, 0, 0})}).sketch));
  const InflationFields df = inflation_fields(disc.triangulation, disc.paneling, 1.0);
  const std::vector<Eigen::Vector2d> dc = section_centres(
      disc.triangulation, disc.paneling, df.f, round_section_factors(disc.triangulation, disc.paneling, df.f), 1.0);
  Eigen::Vector2d mid = Eigen::Vector2d::Zero();
  for (const auto& q : disc.triangulation.points) mid += q;
  mid /= static_cast<double>(disc.triangulation.points.size());
  const double radius = std::sqrt(*std::max_element(df.f.begin(), df.f.end()));
  for (std::size_t v = 0; v < dc.size(); ++v) {
    if (disc.paneling.on_fold[v]) continue;
    EXPECT_LT((dc[v] - mid).norm(), 0.1 * radius);
  }
}

}  // namespace
}  // namespace inkshape::core
