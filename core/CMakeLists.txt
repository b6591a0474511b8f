add_library(inkshape_core
  src/sketch_json.cpp)
add_library(inkshape::core ALIAS inkshape_core)
target_include_directories(inkshape_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(inkshape_core PRIVATE inkshape_warnings nlohmann_json::nlohmann_json)
