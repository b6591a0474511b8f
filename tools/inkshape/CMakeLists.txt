# inkshape: the core's modelling commands on files. One file per command, with what they share.
add_executable(inkshape src/main.cpp src/cli_output.cpp src/inflate_command.cpp src/run_command.cpp
  src/complete_command.cpp src/completion_json.cpp src/completion_svg.cpp)
target_link_libraries(inkshape PRIVATE inkshape::core inkshape::util nlohmann_json::nlohmann_json CLI11::CLI11 inkshape_warnings)
install(TARGETS inkshape RUNTIME DESTINATION bin)
