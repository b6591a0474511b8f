# The daemon <-> viewer protocol (docs/protocol.md): plain C++, shared by the daemon and the
# viewer (no hidapi, no core).
add_library(inkshape_protocol src/protocol.cpp)
add_library(inkshape::protocol ALIAS inkshape_protocol)
target_include_directories(inkshape_protocol PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inkshape_protocol PUBLIC inkshape::util PRIVATE inkshape_warnings)
