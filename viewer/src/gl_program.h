#pragma once

namespace inkshape::viewer {

/// Compiles and links a vertex + fragment shader pair (GLSL 330 core). Throws std::runtime_error
/// with the driver's log when either does not compile or the program does not link.
unsigned compile_program(const char* vertex_source, const char* fragment_source);

}  // namespace inkshape::viewer
