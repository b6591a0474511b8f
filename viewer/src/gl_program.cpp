#include "gl_program.h"

#define GL_GLEXT_PROTOTYPES
#include <stdexcept>
#include <string>

#include <GL/gl.h>
#include <GL/glext.h>

namespace inkshape::viewer {

unsigned compile_program(const char* vs, const char* fs) {
  auto stage = [](GLenum type, const char* src) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024];
      glGetShaderInfoLog(s, sizeof log, nullptr, log);
      glDeleteShader(s);
      throw std::runtime_error(std::string("shader: ") + log);
    }
    return s;
  };
  const GLuint p = glCreateProgram();
  const GLuint a = stage(GL_VERTEX_SHADER, vs), b = stage(GL_FRAGMENT_SHADER, fs);
  glAttachShader(p, a);
  glAttachShader(p, b);
  glLinkProgram(p);
  glDeleteShader(a);
  glDeleteShader(b);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader program does not link");
  return p;
}

}  // namespace inkshape::viewer
