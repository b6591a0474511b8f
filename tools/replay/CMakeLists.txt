add_library(inkshape_replay
  src/hid_recording.cpp
  src/usbhid_dump.cpp
  src/trace_decode.cpp
  src/trace_pen_source.cpp
  src/synth.cpp)
add_library(inkshape::replay ALIAS inkshape_replay)
target_include_directories(inkshape_replay PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(inkshape_replay PUBLIC inkshape::host inkshape::core PRIVATE inkshape::device_proto inkshape_warnings)

add_executable(inkshape-replay src/main.cpp)
target_link_libraries(inkshape-replay PRIVATE inkshape::replay inkshape::host_hid inkshape::viewer
  nlohmann_json::nlohmann_json CLI11::CLI11 inkshape_warnings)
install(TARGETS inkshape-replay RUNTIME DESTINATION bin)
