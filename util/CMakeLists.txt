# The small utilities every program shares: Expected, whole-file reads, atomic writes, and
# `key = value` files, the allocator policy the programs set. Plain C++, no dependencies.
add_library(inkshape_util src/text_file.cpp src/config_lines.cpp src/allocator_policy.cpp)
add_library(inkshape::util ALIAS inkshape_util)
target_include_directories(inkshape_util PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inkshape_util PRIVATE inkshape_warnings)
