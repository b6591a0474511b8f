#include "inkshape/core/geometry/silhouette.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace inkshape::core {

std::size_t Silhouette::area() const {
  std::size_t n = 0;
  for (int y = std::max(y0, 0); y <= y1; ++y)
    for (int x = std::max(x0, 0); x <= x1; ++x) n += at(x, y) ? 1 : 0;
  return n;
}

namespace {

/// An empty mask of the canvas holding the window [wx0, wx1] x [wy0, wy1] (clamped to the canvas).
Silhouette empty_window(int width, int height, int wx0, int wy0, int wx1, int wy1) {
  Silhouette s;
  s.width = width;
  s.height = height;
  s.window_x = std::max(0, wx0);
  s.window_y = std::max(0, wy0);
  s.window_width = std::max(0, std::min(width - 1, wx1) - s.window_x + 1);
  const int rows = std::max(0, std::min(height - 1, wy1) - s.window_y + 1);
  s.covered.assign(static_cast<std::size_t>(s.window_width) * static_cast<std::size_t>(rows), 0);
  s.x0 = width;
  s.y0 = height;
  return s;
}

/// Covers [x0, x1] of row y; the pixels lie in the window.
void cover_span(Silhouette& s, int y, int x0, int x1) {
  const std::size_t start = static_cast<std::size_t>(y - s.window_y) * static_cast<std::size_t>(s.row()) +
                            static_cast<std::size_t>(x0 - s.window_x);
  std::fill_n(s.covered.begin() + static_cast<std::ptrdiff_t>(start), x1 - x0 + 1, std::uint8_t{1});
  s.x0 = std::min(s.x0, x0);
  s.x1 = std::max(s.x1, x1);
  s.y0 = std::min(s.y0, y);
  s.y1 = std::max(s.y1, y);
}

/// Covers the pixels whose centres lie in the projected triangle v, inside the clip [cx0, cx1] x
/// [cy0, cy1]: on each row's centre line, the triangle's x-interval (scanline spans: a sliver's
/// bounding box is much larger than the sliver; its spans are not).
void cover_triangle(Silhouette& s, const Eigen::Vector2d (&v)[3], int cx0, int cy0, int cx1, int cy1) {
  const int ymin = std::max(cy0, static_cast<int>(std::ceil(std::min({v[0].y(), v[1].y(), v[2].y()}) - 0.5)));
  const int ymax = std::min(cy1, static_cast<int>(std::floor(std::max({v[0].y(), v[1].y(), v[2].y()}) - 0.5)));
  if (ymin > ymax || std::max({v[0].x(), v[1].x(), v[2].x()}) < cx0 + 0.5 ||
      std::min({v[0].x(), v[1].x(), v[2].x()}) > cx1 + 0.5)
    return;  // no pixel centre of the clip inside
  double slope[3];
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d &u = v[k], &w = v[(k + 1) % 3];
    slope[k] = u.y() == w.y() ? 0.0 : (w.x() - u.x()) / (w.y() - u.y());
  }
  for (int y = ymin; y <= ymax; ++y) {
    const double yc = y + 0.5;
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d &u = v[k], &w = v[(k + 1) % 3];
      if ((u.y() <= yc) == (w.y() <= yc) && u.y() != yc) continue;
      if (u.y() == w.y()) {
        lo = std::min({lo, u.x(), w.x()});
        hi = std::max({hi, u.x(), w.x()});
        continue;
      }
      const double x = u.x() + (yc - u.y()) * slope[k];
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    const int x0 = std::max(cx0, static_cast<int>(std::ceil(lo - 0.5)));
    const int x1 = std::min(cx1, static_cast<int>(std::floor(hi - 0.5)));
    if (x0 <= x1) cover_span(s, y, x0, x1);
  }
}

}  // namespace

Silhouette rasterize_silhouette(const Mesh& mesh, const View& view, const PixelBox* clip,
                                const Eigen::Isometry3d& to_world) {
  const int cw = view.canvas.width, ch = view.canvas.height;
  const int cx0 = clip ? std::max(0, clip->x0) : 0, cy0 = clip ? std::max(0, clip->y0) : 0;
  const int cx1 = clip ? std::min(cw - 1, clip->x1) : cw - 1, cy1 = clip ? std::min(ch - 1, clip->y1) : ch - 1;
  Silhouette s = empty_window(cw, ch, cx0, cy0, std::max(cx0 - 1, cx1), std::max(cy0 - 1, cy1));
  if (cx0 > cx1 || cy0 > cy1) return s;
  std::vector<Eigen::Vector2d> p(mesh.positions.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = view.world_to_canvas(to_world * mesh.positions[i]).head<2>();
  const Eigen::Vector3d eye = to_world.linear().transpose() * view.toward_eye();  // in the mesh's frame
  for (const auto& t : mesh.triangles) {
    // A closed surface's projection is covered by its front-facing triangles alone.
    const Eigen::Vector3d& wa = mesh.positions[t[0]];
    if ((mesh.positions[t[1]] - wa).cross(mesh.positions[t[2]] - wa).dot(eye) < 0) continue;
    const Eigen::Vector2d v[3] = {p[t[0]], p[t[1]], p[t[2]]};
    const double area = (v[1] - v[0]).x() * (v[2] - v[0]).y() - (v[1] - v[0]).y() * (v[2] - v[0]).x();
    if (area != 0.0) cover_triangle(s, v, cx0, cy0, cx1, cy1);
  }
  return s;
}

PixelBox projected_bounds(const Mesh& mesh, const View& view, const Eigen::Isometry3d& to_world) {
  const auto [lo, hi] = mesh.bounds();
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d c = view.world_to_canvas(to_world * corner);
    x0 = std::min(x0, c.x()), y0 = std::min(y0, c.y()), x1 = std::max(x1, c.x()), y1 = std::max(y1, c.y());
  }
  auto pixel = [](double v) { return static_cast<int>(std::clamp(std::floor(v), -1e9, 1e9)); };
  return {pixel(x0) - 1, pixel(y0) - 1, pixel(x1) + 1, pixel(y1) + 1};
}

Silhouette dilate(const Silhouette& s, int r) {
  if (r <= 0 || s.x1 < s.x0) return s;
  Silhouette out = empty_window(s.width, s.height, s.x0 - r, s.y0 - r, s.x1 + r, s.y1 + r);
  std::vector<std::pair<int, int>> disc;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= r * r) disc.emplace_back(dx, dy);
  for (int y = s.y0; y <= s.y1; ++y)
    for (int x = s.x0; x <= s.x1; ++x) {
      if (!s.at(x, y)) continue;
      cover_span(out, y, x, x);
      // Only boundary pixels can grow the mask.
      if (s.at(x - 1, y) && s.at(x + 1, y) && s.at(x, y - 1) && s.at(x, y + 1)) continue;
      for (auto [dx, dy] : disc) {
        const int u = x + dx, v = y + dy;
        if (u < 0 || v < 0 || u >= s.width || v >= s.height) continue;
        cover_span(out, v, u, u);
      }
    }
  out.x0 = std::max(0, s.x0 - r);
  out.y0 = std::max(0, s.y0 - r);
  out.x1 = std::min(s.width - 1, s.x1 + r);
  out.y1 = std::min(s.height - 1, s.y1 + r);
  return out;
}

std::size_t overlap_area(const Silhouette& a, const Silhouette& b) {
  // Covered pixels lie in each mask's window: the rows and columns common to both boxes and both
  // windows, a row of bytes at a time.
  const int x0 = std::max({a.x0, b.x0, a.window_x, b.window_x, 0});
  const int x1 = std::min({a.x1, b.x1, a.window_x + a.row() - 1, b.window_x + b.row() - 1, a.width - 1, b.width - 1});
  const int y0 = std::max({a.y0, b.y0, a.window_y, b.window_y, 0});
  const int y1 = std::min({a.y1, b.y1, a.height - 1, b.height - 1});
  auto row_of = [x0](const Silhouette& s, int y) -> const std::uint8_t* {
    const std::size_t i = static_cast<std::size_t>(y - s.window_y) * static_cast<std::size_t>(s.row()) +
                          static_cast<std::size_t>(x0 - s.window_x);
    return i + 1 <= s.covered.size() ? s.covered.data() + i : nullptr;
  };
  std::size_t n = 0;
  for (int y = y0; y <= y1 && x0 <= x1; ++y) {
    const std::uint8_t *pa = row_of(a, y), *pb = row_of(b, y);
    if (pa == nullptr || pb == nullptr) break;  // past the last row of a window
    // Covered bytes are 0 or 1: eight at a time, the bytes of their AND summed by one multiply
    // (each byte of the product's top one adds up those below it; the sum is at most 8).
    const int len = x1 - x0 + 1;
    int i = 0;
    for (; i + 8 <= len; i += 8) {
      std::uint64_t wa = 0, wb = 0;
      std::memcpy(&wa, pa + i, 8);
      std::memcpy(&wb, pb + i, 8);
      n += static_cast<std::size_t>(((wa & wb) * 0x0101010101010101ULL) >> 56);
    }
    for (; i < len; ++i) n += static_cast<std::size_t>(pa[i] & pb[i]);
  }
  return n;
}

double intersection_over_union(const Silhouette& a, const Silhouette& b) {
  const std::size_t inter = overlap_area(a, b);
  const std::size_t uni = a.area() + b.area() - inter;
  return uni == 0 ? 1.0 : static_cast<double>(inter) / static_cast<double>(uni);
}

}  // namespace inkshape::core
