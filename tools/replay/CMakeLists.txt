# Traces as input: decoding a whole recording into a sketch, and synthesizing traces from
# sketches with the reference firmware (the trace readers and their PenSource live in host/).
add_library(inkshape_replay
  src/trace_decode.cpp
  src/synth.cpp)
add_library(inkshape::replay ALIAS inkshape_replay)
target_include_directories(inkshape_replay PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inkshape_replay PUBLIC inkshape::host PRIVATE inkshape::device_proto inkshape_warnings)

add_executable(inkshape-replay src/main.cpp src/tablet_commands.cpp)
target_link_libraries(inkshape-replay PRIVATE inkshape::replay inkshape::host_hidapi inkshape::host_tablets inkshape::viewer inkshape::core_io
  nlohmann_json::nlohmann_json CLI11::CLI11 inkshape_warnings)
install(TARGETS inkshape-replay RUNTIME DESTINATION bin)
