#pragma once

// A small software renderer for the fidelity sweep's pictures: meshes seen orthographically from a
// given direction, z-buffered, smooth-shaded by one light, side by side in one picture.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace inkshape::core::render {

struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  Picture(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 255) {}
};

struct Shape {
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> t;
  Eigen::Vector3d colour{0.85, 0.55, 0.35};
  bool wire = false;  // flat-shaded, with its edges drawn: to see the triangles of a close-up
};

/// Draws `shapes` into the tile of `pic` at (x0, y0), size s x s, seen along -z of `view` (world to
/// view), `scale` pixels per world unit about `centre`.
inline void draw(Picture& pic, int x0, int y0, int s, const std::vector<Shape>& shapes, const Eigen::Matrix3d& view,
                 const Eigen::Vector3d& centre, double scale) {
  std::vector<double> depth(static_cast<std::size_t>(s) * s, -1e300);
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, 0.6, 1.0).normalized();
  for (const Shape& shape : shapes) {
    std::vector<Eigen::Vector3d> q, n(shape.p.size(), Eigen::Vector3d::Zero());
    for (const auto& p : shape.p) q.push_back(view * (p - centre));
    for (const auto& t : shape.t) {
      const Eigen::Vector3d fn = (q[t[1]] - q[t[0]]).cross(q[t[2]] - q[t[0]]);
      for (int v : t) n[v] += fn;
    }
    for (auto& v : n) v.normalize();
    for (const auto& t : shape.t) {
      std::array<Eigen::Vector2d, 3> sp;
      for (int c = 0; c < 3; ++c) sp[c] = {s / 2.0 + scale * q[t[c]].x(), s / 2.0 - scale * q[t[c]].y()};
      const double area = (sp[1] - sp[0]).x() * (sp[2] - sp[0]).y() - (sp[1] - sp[0]).y() * (sp[2] - sp[0]).x();
      if (std::abs(area) < 1e-12) continue;
      const int xa = std::max(0, static_cast<int>(std::floor(std::min({sp[0].x(), sp[1].x(), sp[2].x()}))));
      const int xb = std::min(s - 1, static_cast<int>(std::ceil(std::max({sp[0].x(), sp[1].x(), sp[2].x()}))));
      const int ya = std::max(0, static_cast<int>(std::floor(std::min({sp[0].y(), sp[1].y(), sp[2].y()}))));
      const int yb = std::min(s - 1, static_cast<int>(std::ceil(std::max({sp[0].y(), sp[1].y(), sp[2].y()}))));
      for (int y = ya; y <= yb; ++y)
        for (int x = xa; x <= xb; ++x) {
          const Eigen::Vector2d c(x + 0.5, y + 0.5);
          auto edge = [&](int i, int j) {
            return ((sp[j] - sp[i]).x() * (c - sp[i]).y() - (sp[j] - sp[i]).y() * (c - sp[i]).x()) / area;
          };
          const double w0 = edge(1, 2), w1 = edge(2, 0), w2 = edge(0, 1);
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          const double z = w0 * q[t[0]].z() + w1 * q[t[1]].z() + w2 * q[t[2]].z();
          double& d = depth[static_cast<std::size_t>(y) * s + x];
          if (z <= d) continue;
          d = z;
          Eigen::Vector3d nn = shape.wire ? (q[t[1]] - q[t[0]]).cross(q[t[2]] - q[t[0]]).normalized()
                                          : (w0 * n[t[0]] + w1 * n[t[1]] + w2 * n[t[2]]).normalized();
          if (nn.z() < 0) nn = -nn;  // a back face seen through a gap: shade it as a front
          double shade = 0.25 + 0.75 * std::max(0.0, nn.dot(light));
          if (shape.wire) {
            const double px_to_edge = std::abs(area) * std::min({w0 / (sp[2] - sp[1]).norm(), w1 / (sp[0] - sp[2]).norm(),
                                                                 w2 / (sp[1] - sp[0]).norm()});
            if (px_to_edge < 0.6) shade *= 0.45;
          }
          unsigned char* px = &pic.rgb[(static_cast<std::size_t>(y0 + y) * pic.width + x0 + x) * 3];
          for (int k = 0; k < 3; ++k) px[k] = static_cast<unsigned char>(std::clamp(255 * shade * shape.colour[k], 0.0, 255.0));
        }
    }
  }
}

inline bool write_png(const Picture& pic, const std::string& path) {
  return stbi_write_png(path.c_str(), pic.width, pic.height, 3, pic.rgb.data(), pic.width * 3) != 0;
}

}  // namespace inkshape::core::render
