# The GLFW viewer (inkshape-view) arrives with the live-sketching issue; what the viewer part
# holds today is the 2D drawing of strokes that the main job writes as a PNG.
add_library(inkshape_viewer
  src/ink_image.cpp)
add_library(inkshape::viewer ALIAS inkshape_viewer)
target_include_directories(inkshape_viewer PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inkshape_viewer PUBLIC inkshape::core PRIVATE inkshape_warnings PNG::PNG)
