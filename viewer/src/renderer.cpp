#include "renderer.h"

#include "gl_program.h"

#define GL_GLEXT_PROTOTYPES
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <GL/gl.h>
#include <GL/glext.h>

namespace inkshape::viewer {

namespace {

/// Overlay labels (docs/protocol.md): 0 a drawn contour, 1 and 2 hidden contours (dashed, coloured
/// as `inkshape complete --svg`), 3 a hidden cusp's marker, 4 a control point's handle; 5 a curve,
/// 6 its epipolar lines (dim, under it), 7 the square a section is drawn on.
std::array<float, 3> overlay_colour(std::uint8_t label) {
  switch (label) {
    case 0: return {0.95f, 0.95f, 0.98f};
    case 1: return {0.3f, 0.5f, 1.0f};
    case 2: return {1.0f, 0.3f, 0.3f};
    case 3: return {1.0f, 0.3f, 1.0f};
    case 5: return {0.3f, 1.0f, 0.5f};
    case 6: return {0.4f, 0.5f, 0.65f};
    case 7: return {0.75f, 0.75f, 0.75f};
    default: return {1.0f, 0.85f, 0.2f};
  }
}

/// A polyline cut into dashes `on` long with gaps `off` long (canvas pixels).
std::vector<std::vector<std::array<float, 2>>> dashes(const std::vector<std::array<float, 2>>& q, float on, float off) {
  std::vector<std::vector<std::array<float, 2>>> out;
  if (q.size() < 2) return out;
  bool drawing = true;
  float left = on;
  out.push_back({q[0]});
  for (std::size_t i = 1; i < q.size(); ++i) {
    std::array<float, 2> a = q[i - 1];
    const std::array<float, 2> b = q[i];
    float len = std::hypot(b[0] - a[0], b[1] - a[1]);
    while (len > left) {
      const float t = left / len;
      a = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])};
      len -= left;
      if (drawing) out.back().push_back(a);
      drawing = !drawing;
      if (drawing) out.push_back({a});
      left = drawing ? on : off;
    }
    left -= len;
    if (drawing) out.back().push_back(b);
  }
  if (out.back().size() < 2) out.pop_back();
  return out;
}

}  // namespace

namespace {

const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model, view, projection;
uniform float flatten_y;   // shadows: squash onto the ground when >= -1e8
out vec3 n_view;
void main() {
  vec4 world = model * vec4(position, 1.0);
  if (flatten_y > -1e8) world.y = flatten_y;
  n_view = mat3(view * model) * normal;
  gl_Position = projection * view * world;
})";
const char* kMeshFs = R"(#version 330 core
in vec3 n_view;
uniform vec3 colour;
uniform float shade;       // 1: lit, 0: flat colour
out vec4 frag;
void main() {
  vec3 n = normalize(n_view);
  if (!gl_FrontFacing) n = -n;
  float d = max(dot(n, normalize(vec3(0.35, 0.55, 1.0))), 0.0);
  float s = pow(max(dot(n, normalize(vec3(0.2, 0.3, 1.0))), 0.0), 24.0);
  vec3 lit = colour * (0.28 + 0.72 * d) + vec3(0.18) * s;
  frag = vec4(mix(colour, lit, shade), 1.0);
})";
const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 view, projection;
void main() { gl_Position = projection * view * vec4(position, 1.0); })";
const char* kLineFs = R"(#version 330 core
uniform vec3 colour;
out vec4 frag;
void main() { frag = vec4(colour, 1.0); })";

void set_matrix(unsigned program, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());
}

}  // namespace

Renderer::Renderer() {
  program_ = compile_program(kMeshVs, kMeshFs);
  flat_program_ = compile_program(kLineVs, kLineFs);
  glGenVertexArrays(1, &line_vao_);
  glGenBuffers(1, &line_vbo_);
  glEnable(GL_DEPTH_TEST);
}

Renderer::~Renderer() {
  clear();
  glDeleteBuffers(1, &line_vbo_);
  glDeleteVertexArrays(1, &line_vao_);
  glDeleteProgram(program_);
  glDeleteProgram(flat_program_);
}

void Renderer::set_mesh(const protocol::MeshFrame& m) {
  Part& p = parts_[m.part];
  if (!p.vao) {
    glGenVertexArrays(1, &p.vao);
    glGenBuffers(1, &p.vbo);
    glGenBuffers(1, &p.ebo);
  }
  std::vector<float> interleaved;
  interleaved.reserve(m.positions.size() * 2);
  for (std::size_t i = 0; i + 2 < m.positions.size(); i += 3) {
    interleaved.insert(interleaved.end(), {m.positions[i], m.positions[i + 1], m.positions[i + 2]});
    interleaved.insert(interleaved.end(), {m.normals[i], m.normals[i + 1], m.normals[i + 2]});
  }
  glBindVertexArray(p.vao);
  glBindBuffer(GL_ARRAY_BUFFER, p.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
               m.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  p.count = static_cast<int>(m.indices.size());
  p.transform = m.transform;
  p.colour = protocol::part_colour(m.part);
  const Eigen::Map<const Eigen::Matrix4f> t(m.transform.data());
  p.min_y = 1e9f;
  for (std::size_t i = 0; i + 2 < m.positions.size(); i += 3)
    p.min_y = std::min(p.min_y, (t * Eigen::Vector4f(m.positions[i], m.positions[i + 1], m.positions[i + 2], 1)).y());
}

void Renderer::remove(std::uint32_t part) {
  auto it = parts_.find(part);
  if (it == parts_.end()) return;
  glDeleteBuffers(1, &it->second.vbo);
  glDeleteBuffers(1, &it->second.ebo);
  glDeleteVertexArrays(1, &it->second.vao);
  parts_.erase(it);
}

void Renderer::clear() {
  while (!parts_.empty()) remove(parts_.begin()->first);
  ink_.clear();
}

void Renderer::ink(const protocol::Ink& ink) {
  if (ink.state != protocol::Ink::State::drawing) {
    ink_.clear();
    return;
  }
  ink_.insert(ink_.end(), ink.points.begin(), ink.points.end());
}

void Renderer::draw(const Camera& camera, int width, int height, int canvas_width, int canvas_height, bool grid) {
  glViewport(0, 0, width, height);
  glClearColor(0.13f, 0.14f, 0.16f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Eigen::Matrix4f view = camera.view().cast<float>();
  const Eigen::Matrix4f proj = camera.projection(width, height).cast<float>();
  const float cw = static_cast<float>(std::max(canvas_width, 1)), ch = static_cast<float>(canvas_height);
  float ground = -3.0f * ch / cw;
  for (const auto& [id, p] : parts_) ground = std::min(ground, p.min_y - 0.02f);
  // Seen from below, the ground would hide the parts' undersides: no grid or shadows then.
  grid = grid && view(2, 1) >= 0.0f;
  if (grid) {
    std::vector<float> g;
    for (int i = -12; i <= 12; ++i) {
      const float v = static_cast<float>(i) * 0.5f;
      g.insert(g.end(), {v, ground, -6.0f, v, ground, 6.0f, -6.0f, ground, v, 6.0f, ground, v});
    }
    draw_lines(g, GL_LINES, {0.26f, 0.28f, 0.31f}, view, proj);
  }
  draw_parts(view, proj, grid ? std::optional<float>(ground) : std::nullopt);
  draw_overlay(view, proj, cw, ch);
}

void Renderer::draw_lines(const std::vector<float>& xyz, unsigned mode, std::array<float, 3> colour,
                          const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj) {
  if (xyz.empty()) return;
  glUseProgram(flat_program_);
  set_matrix(flat_program_, "view", view);
  set_matrix(flat_program_, "projection", proj);
  glUniform3f(glGetUniformLocation(flat_program_, "colour"), colour[0], colour[1], colour[2]);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(xyz.size() * sizeof(float)), xyz.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glDrawArrays(mode, 0, static_cast<GLsizei>(xyz.size() / 3));
  glBindVertexArray(0);
}

// The parts, lit, each with its shadow squashed onto the ground when there is one.
void Renderer::draw_parts(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj, std::optional<float> ground) {
  glUseProgram(program_);
  set_matrix(program_, "view", view);
  set_matrix(program_, "projection", proj);
  for (const auto& [id, p] : parts_) {
    set_matrix(program_, "model", Eigen::Map<const Eigen::Matrix4f>(p.transform.data()));
    glBindVertexArray(p.vao);
    if (ground) {  // the shadow hint: the part squashed onto the ground, pulled in front of the grid
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(-2.0f, -2.0f);
      glUniform1f(glGetUniformLocation(program_, "flatten_y"), *ground);
      glUniform1f(glGetUniformLocation(program_, "shade"), 0.0f);
      glUniform3f(glGetUniformLocation(program_, "colour"), 0.09f, 0.095f, 0.11f);
      glDrawElements(GL_TRIANGLES, p.count, GL_UNSIGNED_INT, nullptr);
      glDisable(GL_POLYGON_OFFSET_FILL);
    }
    glUniform1f(glGetUniformLocation(program_, "flatten_y"), -1e9f);
    glUniform1f(glGetUniformLocation(program_, "shade"), 1.0f);
    glUniform3f(glGetUniformLocation(program_, "colour"), p.colour[0], p.colour[1], p.colour[2]);
    glDrawElements(GL_TRIANGLES, p.count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
}

// The live stroke and the overlays, on the plane through the origin facing the eye, drawn over
// everything.
void Renderer::draw_overlay(const Eigen::Matrix4f& view, const Eigen::Matrix4f& proj, float cw, float ch) {
  const Eigen::Matrix3f to_world = view.topLeftCorner<3, 3>().transpose();
  const float s = 6.0f / cw;
  auto canvas_line = [&](auto begin, auto end, std::array<float, 3> colour) {
    std::vector<float> xyz;
    for (auto it = begin; it != end; ++it) {
      const Eigen::Vector3f w = to_world * Eigen::Vector3f(((*it)[0] - cw / 2.0f) * s, (ch / 2.0f - (*it)[1]) * s, 0);
      xyz.insert(xyz.end(), {w.x(), w.y(), w.z()});
    }
    draw_lines(xyz, GL_LINE_STRIP, colour, view, proj);
  };
  glDisable(GL_DEPTH_TEST);
  for (const auto& c : overlay_.curves) {
    const std::array<float, 3> colour = overlay_colour(c.label);
    if (c.label == 1 || c.label == 2) {
      for (const auto& dash : dashes(c.points, 7.0f, 5.0f)) canvas_line(dash.begin(), dash.end(), colour);
    } else {
      canvas_line(c.points.begin(), c.points.end(), colour);
    }
  }
  if (!ink_.empty()) canvas_line(ink_.begin(), ink_.end(), {0.95f, 0.95f, 0.98f});
  glEnable(GL_DEPTH_TEST);
}

}  // namespace inkshape::viewer
