add_executable(inkshape src/main.cpp)
target_link_libraries(inkshape PRIVATE inkshape::core inkshape::util nlohmann_json::nlohmann_json CLI11::CLI11 inkshape_warnings)
install(TARGETS inkshape RUNTIME DESTINATION bin)
