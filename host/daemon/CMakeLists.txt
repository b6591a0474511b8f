# The daemon's engine: pen path -> modelling session -> viewers on the socket and exports; and the
# daemon itself, inkshaped, which opens every kind of source.
add_library(inkshape_daemon
  src/daemon.cpp
  src/daemon_setup.cpp
  src/pen_input.cpp
  src/mode_tool.cpp
  src/blob_tool.cpp
  src/contour_tool.cpp
  src/curve_tool.cpp
  src/kiosk_reset.cpp
  src/kiosk_config.cpp
  src/contour_overlay.cpp
  src/curve_overlay.cpp
  src/curve_pen.cpp
  src/mesh_server.cpp
  src/scene_frames.cpp
  src/scene_writer.cpp)
add_library(inkshape::daemon ALIAS inkshape_daemon)
target_include_directories(inkshape_daemon PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inkshape_daemon PUBLIC inkshape::host_pen inkshape::protocol inkshape::core_scene
  PRIVATE inkshape::core inkshape_warnings)

add_executable(inkshaped src/inkshaped.cpp)
target_link_libraries(inkshaped PRIVATE inkshape::daemon inkshape::host inkshape::host_tablets inkshape::util CLI11::CLI11
  inkshape_warnings)
# Where it always was in a build tree (build/host/inkshaped): scripts, tests and users run it there.
set_target_properties(inkshaped PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/host)
install(TARGETS inkshaped RUNTIME DESTINATION bin)
