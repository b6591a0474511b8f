#pragma once

#include <cstdint>
#include <vector>

#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// A coverage mask over the canvas: which pixels a shape covers in a view.
struct Silhouette {
  int width = 0, height = 0;
  std::vector<std::uint8_t> covered;     // row-major, 1 = covered
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // bounding box of the covered pixels (inclusive)

  std::size_t area() const;
  bool at(int x, int y) const {
    return x >= 0 && y >= 0 && x < width && y < height && covered[static_cast<std::size_t>(y) * width + x];
  }
};

/// Software rasterizer of a world-space mesh's projection (seed §4.3.2 renders blobs off-screen
/// to compare their pixels; this does the same without a GPU): a pixel is covered when its centre
/// lies in a projected front-facing triangle (for a closed mesh, those cover its projection),
/// filled by scanline spans.
/// Only pixels inside `clip` (x0, y0, x1, y1 inclusive) are rasterized when it is given: the
/// hierarchy compares pixels inside the new blob's bounding box only (seed §4.3.2 step 2).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};
Silhouette rasterize_silhouette(const Mesh& mesh, const View& view, const PixelBox* clip = nullptr,
                                const Eigen::Isometry3d& to_world = Eigen::Isometry3d::Identity());

/// The mask grown by a disc of `radius` pixels.
Silhouette dilate(const Silhouette& s, int radius);

/// Pixels covered by both masks.
std::size_t overlap_area(const Silhouette& a, const Silhouette& b);

/// Intersection over union of two masks (1 when both are empty).
double intersection_over_union(const Silhouette& a, const Silhouette& b);

}  // namespace inkshape::core
