#pragma once

#include <cstdint>
#include <vector>

#include "inkshape/core/geometry/mesh.h"
#include "inkshape/core/sketch/view.h"

namespace inkshape::core {

/// A coverage mask over the canvas: which pixels a shape covers in a view. It holds a window of
/// the canvas (the whole canvas unless rasterized clipped); pixels outside it are not covered.
struct Silhouette {
  int width = 0, height = 0;             // the canvas
  std::vector<std::uint8_t> covered;     // row-major over the window, 1 = covered
  int window_x = 0, window_y = 0;        // the canvas pixel of covered[0]
  int window_width = 0;                  // the window's row length; 0: the canvas's width
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // bounding box of the covered pixels (inclusive)

  std::size_t area() const;
  int row() const { return window_width > 0 ? window_width : width; }
  bool at(int x, int y) const {
    const int u = x - window_x, v = y - window_y, r = row();
    if (u < 0 || v < 0 || u >= r || x >= width || y >= height) return false;
    const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(r) + static_cast<std::size_t>(u);
    return i < covered.size() && covered[i];
  }
};

/// Software rasterizer of a world-space mesh's projection (seed §4.3.2 renders blobs off-screen
/// to compare their pixels; this does the same without a GPU): a pixel is covered when its centre
/// lies in a projected front-facing triangle (for a closed mesh, those cover its projection),
/// filled by scanline spans.
/// Only pixels inside `clip` (x0, y0, x1, y1 inclusive) are rasterized when it is given, and the
/// mask holds that window alone: the hierarchy compares pixels inside the new blob's bounding box
/// only (seed §4.3.2 step 2), against every part of the scene.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};
Silhouette rasterize_silhouette(const Mesh& mesh, const View& view, const PixelBox* clip = nullptr,
                                const Eigen::Isometry3d& to_world = Eigen::Isometry3d::Identity());

/// The pixels the projection of the mesh's bounding box covers (its eight corners'), grown by one:
/// no pixel outside can be in the mesh's silhouette.
PixelBox projected_bounds(const Mesh& mesh, const View& view,
                          const Eigen::Isometry3d& to_world = Eigen::Isometry3d::Identity());

/// The mask grown by a disc of `radius` pixels.
Silhouette dilate(const Silhouette& s, int radius);

/// Pixels covered by both masks.
std::size_t overlap_area(const Silhouette& a, const Silhouette& b);

/// Intersection over union of two masks (1 when both are empty).
double intersection_over_union(const Silhouette& a, const Silhouette& b);

}  // namespace inkshape::core
