#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "inkshape/protocol/protocol.h"
#include "inkshape/viewer/camera.h"

namespace inkshape::viewer {

/// OpenGL 3.3 core drawing of the scene: smooth-shaded parts, a ground grid with shadows, the
/// live ink. Needs a current context.
class Renderer {
 public:
  Renderer();
  ~Renderer();
  void set_mesh(const protocol::MeshFrame& m);
  void remove(std::uint32_t part);
  void clear();
  /// Live ink: points of the stroke being drawn (canvas px); cleared when it ends.
  void ink(const protocol::Ink& ink);
  /// 2D curves over the drawing (contour mode: drawn and hidden contours, hidden cusps, handles).
  void overlay(const protocol::Overlay& o) { overlay_ = o; }
  void draw(const Camera& camera, int width, int height, int canvas_width, int canvas_height, bool grid);
  std::size_t part_count() const { return parts_.size(); }

 private:
  struct Part {
    unsigned vao = 0, vbo = 0, ebo = 0;
    int count = 0;
    std::array<float, 16> transform{};
    std::array<float, 3> colour{};
    float min_y = 0;  // lowest world y, for the ground
  };
  void draw_lines(const std::vector<float>& xyz, unsigned mode, std::array<float, 3> colour, const Eigen::Matrix4f& view,
                  const Eigen::Matrix4f& proj);
  void draw_parts(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj, std::optional<float> ground);
  void draw_overlay(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj, float cw, float ch);
  unsigned program_ = 0, flat_program_ = 0;
  unsigned line_vao_ = 0, line_vbo_ = 0;
  std::map<std::uint32_t, Part> parts_;
  std::vector<std::array<float, 3>> ink_;
  protocol::Overlay overlay_;
};

}  // namespace inkshape::viewer
