#include "inkshape/core/geometry/silhouette.h"

#include <algorithm>
#include <cmath>

namespace inkshape::core {

std::size_t Silhouette::area() const {
  std::size_t n = 0;
  for (int y = std::max(y0, 0); y <= y1; ++y)
    for (int x = std::max(x0, 0); x <= x1; ++x) n += covered[static_cast<std::size_t>(y) * width + x];
  return n;
}

Silhouette rasterize_silhouette(const Mesh& mesh, const View& view, const PixelBox* clip,
                                const Eigen::Isometry3d& to_world) {
  Silhouette s;
  s.width = view.canvas.width;
  s.height = view.canvas.height;
  s.covered.assign(static_cast<std::size_t>(s.width) * s.height, 0);
  s.x0 = s.width;
  s.y0 = s.height;
  const int cx0 = clip ? std::max(0, clip->x0) : 0, cy0 = clip ? std::max(0, clip->y0) : 0;
  const int cx1 = clip ? std::min(s.width - 1, clip->x1) : s.width - 1,
            cy1 = clip ? std::min(s.height - 1, clip->y1) : s.height - 1;
  if (cx0 > cx1 || cy0 > cy1) return s;
  std::vector<Eigen::Vector2d> p(mesh.positions.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = view.world_to_canvas(to_world * mesh.positions[i]).head<2>();
  const Eigen::Vector3d eye = to_world.linear().transpose() * view.toward_eye();  // in the mesh's frame
  for (const auto& t : mesh.triangles) {
    // A closed surface's projection is covered by its front-facing triangles alone.
    const Eigen::Vector3d& wa = mesh.positions[t[0]];
    if ((mesh.positions[t[1]] - wa).cross(mesh.positions[t[2]] - wa).dot(eye) < 0) continue;
    const Eigen::Vector2d a = p[t[0]], b = p[t[1]], c = p[t[2]];
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (area == 0.0) continue;
    const int ymin = std::max(cy0, static_cast<int>(std::ceil(std::min({a.y(), b.y(), c.y()}) - 0.5)));
    const int ymax = std::min(cy1, static_cast<int>(std::floor(std::max({a.y(), b.y(), c.y()}) - 0.5)));
    // Scanline spans: the triangle's x-interval on each row's centre line (a sliver's bounding
    // box is much larger than the sliver; its spans are not).
    const Eigen::Vector2d v[3] = {a, b, c};
    for (int y = ymin; y <= ymax; ++y) {
      const double yc = y + 0.5;
      double lo = 1e300, hi = -1e300;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d& u = v[k];
        const Eigen::Vector2d& w = v[(k + 1) % 3];
        if ((u.y() <= yc) == (w.y() <= yc) && u.y() != yc) continue;
        if (u.y() == w.y()) {
          lo = std::min({lo, u.x(), w.x()});
          hi = std::max({hi, u.x(), w.x()});
          continue;
        }
        const double x = u.x() + (yc - u.y()) * (w.x() - u.x()) / (w.y() - u.y());
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      const int x0 = std::max(cx0, static_cast<int>(std::ceil(lo - 0.5)));
      const int x1 = std::min(cx1, static_cast<int>(std::floor(hi - 0.5)));
      if (x0 > x1) continue;
      std::fill(s.covered.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * s.width + x0),
                s.covered.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * s.width + x1 + 1), 1);
      s.x0 = std::min(s.x0, x0);
      s.x1 = std::max(s.x1, x1);
      s.y0 = std::min(s.y0, y);
      s.y1 = std::max(s.y1, y);
    }
  }
  return s;
}

Silhouette dilate(const Silhouette& s, int r) {
  Silhouette out = s;
  if (r <= 0 || s.x1 < s.x0) return out;
  std::vector<std::pair<int, int>> disc;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= r * r) disc.emplace_back(dx, dy);
  for (int y = s.y0; y <= s.y1; ++y)
    for (int x = s.x0; x <= s.x1; ++x) {
      if (!s.at(x, y)) continue;
      // Only boundary pixels can grow the mask.
      if (s.at(x - 1, y) && s.at(x + 1, y) && s.at(x, y - 1) && s.at(x, y + 1)) continue;
      for (auto [dx, dy] : disc) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= s.width || v >= s.height) continue;
        out.covered[static_cast<std::size_t>(v) * s.width + u] = 1;
      }
    }
  out.x0 = std::max(0, s.x0 - r);
  out.y0 = std::max(0, s.y0 - r);
  out.x1 = std::min(s.width - 1, s.x1 + r);
  out.y1 = std::min(s.height - 1, s.y1 + r);
  return out;
}

std::size_t overlap_area(const Silhouette& a, const Silhouette& b) {
  const int x0 = std::max(a.x0, b.x0), x1 = std::min(a.x1, b.x1);
  const int y0 = std::max(a.y0, b.y0), y1 = std::min(a.y1, b.y1);
  std::size_t n = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) n += a.at(x, y) && b.at(x, y);
  return n;
}

double intersection_over_union(const Silhouette& a, const Silhouette& b) {
  const std::size_t inter = overlap_area(a, b);
  const std::size_t uni = a.area() + b.area() - inter;
  return uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
}

}  // namespace inkshape::core
