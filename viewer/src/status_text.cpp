#include "status_text.h"

#include "inkshape/util/text_file.h"

#include "gl_program.h"

#define GL_GLEXT_PROTOTYPES
#include <cstdio>
#include <fstream>
#include <iterator>

#include <GL/gl.h>
#include <GL/glext.h>
#include <stb/stb_truetype.h>

namespace inkshape::viewer {

namespace {

const char* kFontPaths[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"};

const char* kVs = R"(#version 330 core
layout(location = 0) in vec4 vertex;  // xy: pixels from the top-left, zw: texture coordinates
uniform vec2 screen;
out vec2 uv;
void main() {
  uv = vertex.zw;
  gl_Position = vec4(vertex.x / screen.x * 2.0 - 1.0, 1.0 - vertex.y / screen.y * 2.0, 0.0, 1.0);
})";
const char* kFs = R"(#version 330 core
in vec2 uv;
uniform sampler2D atlas;
uniform vec4 colour;
out vec4 frag;
void main() { frag = vec4(colour.rgb, colour.a * (uv.x < 0.0 ? 1.0 : texture(atlas, uv).r)); })";

}  // namespace

StatusText::StatusText() {
  std::vector<unsigned char> ttf;
  for (const char* path : kFontPaths) {
    if (auto bytes = util::read_text_file(path)) {
      ttf.assign(bytes->begin(), bytes->end());
      break;
    }
  }
  if (ttf.empty()) {
    std::fprintf(stderr, "inkshape-view: no DejaVu Sans font found; the status is in the window title only\n");
    return;
  }
  std::vector<unsigned char> atlas(kAtlas * kAtlas);
  std::vector<stbtt_bakedchar> baked(95);
  if (stbtt_BakeFontBitmap(ttf.data(), 0, 16.0f, atlas.data(), kAtlas, kAtlas, 32, 95, baked.data()) <= 0) return;
  for (const stbtt_bakedchar& c : baked)
    glyphs_.push_back({static_cast<float>(c.x0), static_cast<float>(c.y0), static_cast<float>(c.x1),
                       static_cast<float>(c.y1), c.xoff, c.yoff, c.xadvance});
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kAtlas, kAtlas, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  program_ = compile_program(kVs, kFs);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
}

StatusText::~StatusText() {
  if (!texture_) return;
  glDeleteTextures(1, &texture_);
  glDeleteProgram(program_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void StatusText::draw(const std::string& text, int width, int height) {
  if (!texture_) return;
  const float bar = 24.0f, w = static_cast<float>(width), h = static_cast<float>(height);
  std::vector<float> quad = {0, h - bar, -1, -1, w, h - bar, -1, -1, w, h, -1, -1,
                             0, h - bar, -1, -1, w, h,       -1, -1, 0, h, -1, -1};  // the bar (uv < 0: solid)
  std::vector<float> glyphs;
  float x = 8.0f;
  const float baseline = h - 7.0f;
  for (char ch : text) {
    if (ch < 32 || ch > 126) ch = '?';
    const Glyph& g = glyphs_[static_cast<std::size_t>(ch - 32)];
    const float x0 = x + g.xoff, y0 = baseline + g.yoff, x1 = x0 + (g.x1 - g.x0), y1 = y0 + (g.y1 - g.y0);
    const float s = 1.0f / kAtlas;
    const float u0 = g.x0 * s, v0 = g.y0 * s, u1 = g.x1 * s, v1 = g.y1 * s;
    glyphs.insert(glyphs.end(),
                  {x0, y0, u0, v0, x1, y0, u1, v0, x1, y1, u1, v1, x0, y0, u0, v0, x1, y1, u1, v1, x0, y1, u0, v1});
    x += g.advance;
    if (x > w - 8) break;
  }
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(program_);
  glUniform2f(glGetUniformLocation(program_, "screen"), w, h);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glUniform1i(glGetUniformLocation(program_, "atlas"), 0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  auto draw_tris = [&](const std::vector<float>& v, float r, float g, float b, float a) {
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
    glUniform4f(glGetUniformLocation(program_, "colour"), r, g, b, a);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size() / 4));
  };
  draw_tris(quad, 0.05f, 0.05f, 0.06f, 0.75f);
  if (!glyphs.empty()) draw_tris(glyphs, 0.85f, 0.87f, 0.9f, 1.0f);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace inkshape::viewer
