#include "inkshape/core/blobs/inflation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/geometry/polyline.h"
#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

// Proper intersection of segments ab and cd: the parameter along ab, or nothing.
std::optional<double> segment_intersection(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                           const Eigen::Vector2d& d) {
  const Eigen::Vector2d r = b - a, s = d - c;
  const double den = plane::cross(r, s);
  if (std::abs(den) < 1e-15) return std::nullopt;
  const double t = plane::cross(c - a, s) / den;
  const double u = plane::cross(c - a, r) / den;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

// Cuts the overshoot of a stroke whose end crosses its beginning: the loop between the crossing
// segments is kept. Only crossings between the first and the last fifth of the stroke count.
void trim_overshoot(std::vector<Eigen::Vector2d>& p) {
  const std::size_t n = p.size();
  if (n < 4) return;
  const std::size_t head = std::max<std::size_t>(2, n / 5);
  for (std::size_t j = n - 2; j + head >= n - 1 && j > 1; --j) {
    for (std::size_t i = 0; i < head && i + 1 < j; ++i) {
      if (auto t = segment_intersection(p[i], p[i + 1], p[j], p[j + 1])) {
        const Eigen::Vector2d x = p[i] + *t * (p[i + 1] - p[i]);
        std::vector<Eigen::Vector2d> loop;
        loop.push_back(x);
        loop.insert(loop.end(), p.begin() + static_cast<std::ptrdiff_t>(i + 1),
                    p.begin() + static_cast<std::ptrdiff_t>(j + 1));
        p = std::move(loop);
        return;
      }
    }
  }
}

bool crosses_itself(const std::vector<Eigen::Vector2d>& c) {
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing segment
      if (segment_intersection(c[i], c[(i + 1) % n], c[j], c[(j + 1) % n])) return true;
    }
  return false;
}

// The discrete curvature at each vertex of a closed counter-clockwise polygon (positive where it
// turns left, i.e. convex): turning angle over the mean length of the two edges.
std::vector<double> curvatures(const std::vector<Eigen::Vector2d>& c) {
  const std::size_t n = c.size();
  std::vector<double> k(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = c[(i + n - 1) % n], b = c[i], d = c[(i + 1) % n];
    const Eigen::Vector2d e0 = b - a, e1 = d - b;
    const double turn = std::atan2(plane::cross(e0, e1), e0.dot(e1));
    k[i] = turn / (0.5 * (e0.norm() + e1.norm()));
  }
  return k;
}

}  // namespace

/// Refuses a stroke too small to make a blob, naming its size and the smallest that works.
void check_size(const Stroke& stroke, const InflationOptions& options) {
  if (stroke.points.empty()) return;
  double x0 = stroke.points[0].x, x1 = x0, y0 = stroke.points[0].y, y1 = y0;
  for (const StrokePoint& p : stroke.points) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const double across = std::max(x1 - x0, y1 - y0);
  if (across >= options.min_size_px) return;
  char what[160];
  std::snprintf(what, sizeof what, "stroke is %.1f px across; a blob needs a stroke at least %.0f px across", across,
                options.min_size_px);
  throw InvalidInput(what);
}

double pressure_depth_scale(const Stroke& stroke) {
  if (stroke.points.empty()) return 1.0;
  double sum = 0;
  for (const StrokePoint& p : stroke.points) sum += std::clamp(p.pressure, 0.0, 1.0);
  return 0.4 + 1.2 * sum / static_cast<double>(stroke.points.size());
}

InflationInput prepare_inflation(const Stroke& stroke, const View& view, const InflationOptions& options) {
  // View-plane coordinates, y up, world units.
  std::vector<Eigen::Vector2d> raw;
  raw.reserve(stroke.points.size());
  const double s = 1.0 / view.pixels_per_unit();
  for (const StrokePoint& p : stroke.points)
    raw.emplace_back((p.x - view.canvas.width / 2.0) * s, (view.canvas.height / 2.0 - p.y) * s);
  const double stroke_length = polyline_length(raw);
  // Small strokes keep at least ~16 points: 15 px would leave a 40 px circle a triangle.
  const double spacing = std::max(std::min(options.resample_px * s, stroke_length / 16.0),
                                  stroke_length / static_cast<double>(std::max<std::size_t>(options.max_points, 16)));
  std::vector<Eigen::Vector2d> c = resample_polyline(raw, spacing);
  if (c.size() < 3 || !(stroke_length > 0.0)) throw InvalidInput("stroke has fewer than 3 distinct points");
  check_size(stroke, options);
  trim_overshoot(c);
  const double gap = (c.front() - c.back()).norm();
  if (gap > std::max(options.close_gap_px * s, options.close_gap_fraction * stroke_length))
    throw InvalidInput("stroke is open: its ends are " + std::to_string(static_cast<int>(std::lround(gap / s))) +
                       " px apart (draw a closed outline)");
  if (c.size() > 3 && gap < 0.5 * spacing) c.pop_back();  // the end coincides with the start
  if (c.size() < 3) throw InvalidInput("stroke has fewer than 3 distinct points");
  if (crosses_itself(c)) throw InvalidInput("stroke crosses itself (draw a simple closed outline)");
  const double area = signed_area(c);
  if (std::abs(area) < 1e-4 * stroke_length * stroke_length) throw InvalidInput("stroke encloses no area");
  if (area < 0) std::reverse(c.begin(), c.end());

  InflationInput in;
  in.contour = std::move(c);
  in.width = contour_width(in.contour);
  if (options.pressure_depth) in.depth_scale = pressure_depth_scale(stroke);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double a2 = 0.0;
  for (std::size_t i = 0; i < in.contour.size(); ++i) {
    const Eigen::Vector2d& p = in.contour[i];
    const Eigen::Vector2d& q = in.contour[(i + 1) % in.contour.size()];
    const double w = plane::cross(p, q);
    a2 += w;
    centroid += w * (p + q);
  }
  in.centroid = centroid / (3.0 * a2);
  return in;
}

namespace {

/// View-plane points at a depth, in world coordinates.
struct ViewPlane {
  Eigen::Matrix3d to_world;
  Eigen::Vector3d operator()(const Eigen::Vector2d& p, double depth) const {
    return to_world * Eigen::Vector3d(p.x(), p.y(), depth);
  }
};

/// Per vertex of a counter-clockwise contour, its outward unit normal.
std::vector<Eigen::Vector2d> outward_normals(const std::vector<Eigen::Vector2d>& c) {
  const std::size_t n = c.size();
  std::vector<Eigen::Vector2d> outward(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d t = (c[(i + 1) % n] - c[(i + n - 1) % n]).normalized();
    outward[i] = Eigen::Vector2d(t.y(), -t.x());  // right of the tangent: outside a CCW contour
  }
  return outward;
}

/// Depth method (4), the curvature-displaced contour copies.
void add_curvature_copies(const InflationInput& in, const InflationOptions& o, const ViewPlane& world,
                          const std::vector<Eigen::Vector2d>& outward, std::vector<Constraint>& out) {
  // The seed leaves the factor open. We choose it so that a circle becomes a sphere: at
  // height h = copies_factor * width the sphere of radius r is smaller by
  // delta = r - sqrt(r^2 - h^2) = (1 - sqrt(1 - f^2)) r, and with curvature k = 1/r that is
  // delta = (1 - sqrt(1 - f^2)) * k * width^2 when width = r. Displacements are clamped to
  // [-width/2, width] so sharp corners and concave dents cannot throw copies across the shape.
  // These are zero points, each with a plus point outward along the 3D normal of the shape
  // there (tilted by the slope of the copy) so the surface keeps its orientation.
  const std::vector<Eigen::Vector2d>& c = in.contour;
  const double f = std::min(o.copies_factor, 0.95);
  const double h = in.depth_scale * f * in.width;
  const double gain = (1.0 - std::sqrt(1.0 - f * f)) * in.width * in.width;
  const std::vector<double> k = curvatures(c);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double delta = std::clamp(gain * k[i], -0.5 * in.width, in.width);
    const Eigen::Vector2d p = c[i] - delta * outward[i];
    // On a sphere the normal at (r - delta, h) is ((r - delta), h) / r: tilt the 2D normal by
    // the same slope.
    const double radial = std::max(in.width - delta, 1e-6);
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector3d nrm =
          (world.to_world * Eigen::Vector3d(outward[i].x() * radial, outward[i].y() * radial, side * h)).normalized();
      const Eigen::Vector3d zp = world(p, side * h);
      out.push_back({zp, 0.0});
      out.push_back({zp + o.plus_offset * nrm, 1.0});
    }
  }
}

}  // namespace

// seed §4.3.1, "Placing the constraints".
std::vector<Constraint> inflation_constraints(const InflationInput& in, const View& view, const InflationOptions& o) {
  const std::vector<Eigen::Vector2d>& c = in.contour;
  const std::size_t n = c.size();
  const ViewPlane world{view.rotation.transpose()};
  const std::vector<Eigen::Vector2d> outward = outward_normals(c);
  std::vector<Constraint> out;
  out.reserve(4 * n + 2);
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back({world(c[i], 0.0), 0.0});
    out.push_back({world(c[i] + o.plus_offset * outward[i], 0.0), 1.0});
  }
  switch (o.depth) {
    case DepthMethod::centroid:
      out.push_back({world(in.centroid, in.depth_scale * o.depth_constant), 1.0});
      out.push_back({world(in.centroid, -in.depth_scale * o.depth_constant), 1.0});
      break;
    case DepthMethod::width:
      out.push_back({world(in.centroid, in.depth_scale * o.depth_constant * in.width), 1.0});
      out.push_back({world(in.centroid, -in.depth_scale * o.depth_constant * in.width), 1.0});
      break;
    case DepthMethod::contour_copies: {
      const double h = in.depth_scale * o.copies_factor * in.width;
      for (std::size_t i = 0; i < n; ++i) {
        out.push_back({world(c[i], h), 1.0});
        out.push_back({world(c[i], -h), 1.0});
      }
      break;
    }
    case DepthMethod::curvature_copies:
      add_curvature_copies(in, o, world, outward, out);
      // The copies leave the caps free; method (2)'s plus points above and below the centroid
      // close them at about the width.
      out.push_back({world(in.centroid, in.depth_scale * o.depth_constant * in.width), 1.0});
      out.push_back({world(in.centroid, -in.depth_scale * o.depth_constant * in.width), 1.0});
      break;
  }
  return out;
}

}  // namespace inkshape::core
