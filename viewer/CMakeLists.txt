# The 2D drawing of strokes (PNG), used by the replay tool and the viewer's screenshots; the
# viewer's camera and what a press picks in the overlay (tested without a display).
add_library(inkshape_viewer
  src/ink_image.cpp
  src/camera.cpp
  src/overlay_handles.cpp)
add_library(inkshape::viewer ALIAS inkshape_viewer)
target_include_directories(inkshape_viewer PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inkshape_viewer PUBLIC inkshape::core_sketch inkshape::util inkshape::protocol Eigen3::Eigen
  PRIVATE inkshape_warnings PNG::PNG)

# inkshape-view: GLFW + OpenGL 3.3 core. It speaks the protocol only: strokes from the sketch
# folder of the core, nothing of its meshing (no OpenMesh, no tinygltf).
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # stb_truetype for the status line
add_executable(inkshape-view
  src/inkshape_view.cpp
  src/gl_program.cpp
  src/inbox.cpp
  src/renderer.cpp
  src/status_text.cpp
  src/viewer_client.cpp)
target_link_libraries(inkshape-view PRIVATE inkshape::viewer inkshape::protocol glfw OpenGL::GL Eigen3::Eigen CLI11::CLI11
  PkgConfig::STB inkshape_warnings)
install(TARGETS inkshape-view RUNTIME DESTINATION bin)
